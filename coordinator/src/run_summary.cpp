#include "floe/coordinator/run_summary.hpp"

#include <yaml-cpp/yaml.h>

#include <cmath>

namespace floe::coordinator {

namespace {

std::string text_of(const YAML::Node& map, const char* key) {
  const YAML::Node v = map[key];
  return v && v.IsScalar() ? v.as<std::string>() : std::string();
}

double number_of(const YAML::Node& map, const char* key) {
  const YAML::Node v = map[key];
  if (!v || !v.IsScalar()) return NAN;  // missing, or null (a NaN written by the run)
  try {
    return v.as<double>();
  } catch (const YAML::Exception&) {
    return NAN;
  }
}

}  // namespace

RunSummary read_run_summary(const std::filesystem::path& folder) {
  RunSummary s;
  const std::filesystem::path file = folder / "summary.json";
  std::error_code ec;
  if (!std::filesystem::is_regular_file(file, ec)) return s;
  YAML::Node root;
  try {
    root = YAML::LoadFile(file.string());  // JSON is YAML's flow style
  } catch (const YAML::Exception&) {
    return s;
  }
  if (!root.IsMap()) return s;
  s.present = true;
  s.status = text_of(root, "status");
  s.case_name = text_of(root, "case_name");
  s.case_hash = text_of(root, "case_hash");
  s.max_plastic_strain = number_of(root, "max_plastic_strain");
  s.max_plastic_strain_away_from_ends = number_of(root, "max_plastic_strain_away_from_ends");
  return s;
}

}  // namespace floe::coordinator
