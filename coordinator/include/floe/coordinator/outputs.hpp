#pragma once
// The run's own outputs: time series (CSV appended row by row, so a killed run keeps every
// completed step; HDF5 written at the end and on failure) and summary.json.
#include <cstdio>
#include <filesystem>
#include <map>
#include <string>
#include <vector>

namespace floe::coordinator {

class TimeSeries {
 public:
  // Columns are fixed by the first row. Reopening an existing CSV (resume) keeps its first
  // `keep_rows` data rows and appends after them.
  TimeSeries(std::filesystem::path csv, std::filesystem::path h5);
  ~TimeSeries();
  TimeSeries(const TimeSeries&) = delete;
  TimeSeries& operator=(const TimeSeries&) = delete;

  void set_columns(std::vector<std::string> names);
  const std::vector<std::string>& columns() const { return names_; }
  void append(const std::vector<double>& row);
  std::size_t rows() const { return rows_.size(); }
  const std::vector<std::vector<double>>& data() const { return rows_; }
  // Resume: rows already written before the checkpoint.
  void restore(std::vector<std::string> names, std::vector<std::vector<double>> rows);
  // Writes timeseries.h5 (one dataset per column, attribute "units" where known).
  void write_hdf5() const;

 private:
  void open_csv(bool rewrite);
  std::filesystem::path csv_path_, h5_path_;
  std::FILE* csv_ = nullptr;
  std::vector<std::string> names_;
  std::vector<std::vector<double>> rows_;
};

// A tiny JSON writer for summary.json: enough for nested objects, arrays, numbers, strings.
class Json {
 public:
  static Json object();
  static Json array();
  static Json number(double v);
  static Json integer(long long v);
  static Json string(std::string v);
  static Json boolean(bool v);
  Json& set(const std::string& key, Json value);
  Json& push(Json value);
  std::string dump(int indent = 2) const;

 private:
  enum class Kind { object, array, number, integer, string, boolean } kind_ = Kind::object;
  double number_ = 0.0;
  long long integer_ = 0;
  std::string string_;
  std::vector<std::pair<std::string, Json>> members_;
  std::vector<Json> items_;
  void dump_to(std::string& out, int indent, int depth) const;
};

// Writes text to path atomically (temporary file then rename).
void write_file_atomically(const std::filesystem::path& path, const std::string& text);

}  // namespace floe::coordinator
