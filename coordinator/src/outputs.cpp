#include "floe/coordinator/outputs.hpp"

#include <hdf5.h>

#include <cmath>
#include <fstream>
#include <stdexcept>

namespace floe::coordinator {

TimeSeries::TimeSeries(std::filesystem::path csv, std::filesystem::path h5)
    : csv_path_(std::move(csv)), h5_path_(std::move(h5)) {}

TimeSeries::~TimeSeries() {
  if (csv_) std::fclose(csv_);
}

void TimeSeries::open_csv(bool rewrite) {
  if (csv_) std::fclose(csv_);
  csv_ = std::fopen(csv_path_.c_str(), "w");
  if (!csv_) throw std::runtime_error("cannot write " + csv_path_.string());
  for (std::size_t k = 0; k < names_.size(); ++k) std::fprintf(csv_, "%s%s", k ? "," : "", names_[k].c_str());
  std::fprintf(csv_, "\n");
  if (rewrite)
    for (const auto& row : rows_) {
      for (std::size_t k = 0; k < row.size(); ++k) std::fprintf(csv_, "%s%.17g", k ? "," : "", row[k]);
      std::fprintf(csv_, "\n");
    }
  std::fflush(csv_);
}

void TimeSeries::set_columns(std::vector<std::string> names) {
  names_ = std::move(names);
  rows_.clear();
  open_csv(false);
}

void TimeSeries::restore(std::vector<std::string> names, std::vector<std::vector<double>> rows) {
  names_ = std::move(names);
  rows_ = std::move(rows);
  open_csv(true);
}

void TimeSeries::append(const std::vector<double>& row) {
  if (row.size() != names_.size()) throw std::logic_error("TimeSeries: row has the wrong number of columns");
  rows_.push_back(row);
  for (std::size_t k = 0; k < row.size(); ++k) std::fprintf(csv_, "%s%.17g", k ? "," : "", row[k]);
  std::fprintf(csv_, "\n");
  std::fflush(csv_);
}

void TimeSeries::write_hdf5() const {
  const std::filesystem::path tmp = h5_path_.string() + ".tmp";
  const hid_t file = H5Fcreate(tmp.c_str(), H5F_ACC_TRUNC, H5P_DEFAULT, H5P_DEFAULT);
  if (file < 0) throw std::runtime_error("cannot write " + h5_path_.string());
  const hsize_t n = rows_.size();
  std::vector<double> column(n);
  for (std::size_t c = 0; c < names_.size(); ++c) {
    for (std::size_t r = 0; r < n; ++r) column[r] = rows_[r][c];
    const hid_t space = H5Screate_simple(1, &n, nullptr);
    const hid_t set = H5Dcreate2(file, names_[c].c_str(), H5T_IEEE_F64LE, space, H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT);
    if (n) H5Dwrite(set, H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, column.data());
    H5Dclose(set);
    H5Sclose(space);
  }
  H5Fclose(file);
  std::filesystem::rename(tmp, h5_path_);
}

Json Json::object() { return Json{}; }
Json Json::array() {
  Json j;
  j.kind_ = Kind::array;
  return j;
}
Json Json::number(double v) {
  Json j;
  j.kind_ = Kind::number;
  j.number_ = v;
  return j;
}
Json Json::integer(long long v) {
  Json j;
  j.kind_ = Kind::integer;
  j.integer_ = v;
  return j;
}
Json Json::string(std::string v) {
  Json j;
  j.kind_ = Kind::string;
  j.string_ = std::move(v);
  return j;
}
Json Json::boolean(bool v) {
  Json j;
  j.kind_ = Kind::boolean;
  j.integer_ = v;
  return j;
}
Json& Json::set(const std::string& key, Json value) {
  for (auto& m : members_)
    if (m.first == key) {
      m.second = std::move(value);
      return *this;
    }
  members_.emplace_back(key, std::move(value));
  return *this;
}
Json& Json::push(Json value) {
  items_.push_back(std::move(value));
  return *this;
}

namespace {
void escape(std::string& out, const std::string& s) {
  out += '"';
  for (char c : s) {
    switch (c) {
      case '"': out += "\\\""; break;
      case '\\': out += "\\\\"; break;
      case '\n': out += "\\n"; break;
      case '\t': out += "\\t"; break;
      default:
        if (static_cast<unsigned char>(c) < 0x20) {
          char buf[8];
          std::snprintf(buf, sizeof buf, "\\u%04x", c);
          out += buf;
        } else {
          out += c;
        }
    }
  }
  out += '"';
}
}  // namespace

void Json::dump_to(std::string& out, int indent, int depth) const {
  const std::string pad(static_cast<std::size_t>(indent * (depth + 1)), ' ');
  const std::string pad_end(static_cast<std::size_t>(indent * depth), ' ');
  switch (kind_) {
    case Kind::number: {
      if (!std::isfinite(number_)) {
        out += "null";
        break;
      }
      char buf[32];
      std::snprintf(buf, sizeof buf, "%.10g", number_);
      out += buf;
      break;
    }
    case Kind::integer: out += std::to_string(integer_); break;
    case Kind::boolean: out += integer_ ? "true" : "false"; break;
    case Kind::string: escape(out, string_); break;
    case Kind::object:
      if (members_.empty()) {
        out += "{}";
        break;
      }
      out += "{\n";
      for (std::size_t k = 0; k < members_.size(); ++k) {
        out += pad;
        escape(out, members_[k].first);
        out += ": ";
        members_[k].second.dump_to(out, indent, depth + 1);
        out += k + 1 < members_.size() ? ",\n" : "\n";
      }
      out += pad_end + "}";
      break;
    case Kind::array:
      if (items_.empty()) {
        out += "[]";
        break;
      }
      out += "[\n";
      for (std::size_t k = 0; k < items_.size(); ++k) {
        out += pad;
        items_[k].dump_to(out, indent, depth + 1);
        out += k + 1 < items_.size() ? ",\n" : "\n";
      }
      out += pad_end + "]";
      break;
  }
}

std::string Json::dump(int indent) const {
  std::string out;
  dump_to(out, indent, 0);
  out += "\n";
  return out;
}

void write_file_atomically(const std::filesystem::path& path, const std::string& text) {
  const std::filesystem::path tmp = path.string() + ".tmp";
  {
    std::ofstream out(tmp, std::ios::binary | std::ios::trunc);
    if (!out) throw std::runtime_error("cannot write " + tmp.string());
    out << text;
    out.flush();
    if (!out) throw std::runtime_error("cannot write " + tmp.string());
  }
  std::filesystem::rename(tmp, path);
}

}  // namespace floe::coordinator
