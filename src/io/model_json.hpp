// The calibrated model file (`*.model.json`): the vehicle spec it started from, every fitted value,
// the data it was fitted on (file names and content hashes), the fit quality per signal, and the
// program version. Loading it gives the generic model of its spec with the fitted values applied.
#pragma once

#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "calibration.hpp"

namespace lab2road {

inline constexpr const char* kModelFormat = "lab2road.model/1";

struct DataFileRecord {
  std::string role;  // "trip", "bags"
  std::string file;  // as the user named it
  std::string fnv1a64;
  std::size_t rows = 0;
};

// FNV-1a, 64 bit, of a file's bytes, as 16 hex digits: enough to tell whether the data changed.
std::string fnv1a64_hex(const std::string& bytes);
DataFileRecord describe_data_file(const std::string& role, const std::filesystem::path& path, std::size_t rows);

std::string calibrated_model_json(const nlohmann::json& spec, const std::string& spec_file,
                                  const CalibrationResult& calibration, const std::vector<DataFileRecord>& data,
                                  const std::string& program_version);

// A model file is a JSON object whose "format" starts with "lab2road.model".
bool is_model_document(const nlohmann::json& document);

// The fitted values of a model file's "fitted" object; InputError naming the key otherwise.
CalibratedValues parse_calibrated_values(const nlohmann::json& fitted, const std::string& source);

// A model's effects (a diagnosis adds one) as the model file's "effects" object: {id: strength}.
nlohmann::json effects_json(const Effects& effects);
// InputError naming the key for an unknown id or a strength that is not a finite number.
Effects parse_effects(const nlohmann::json& effects, const std::string& source);

// A one-line summary per fitted component, for reports ("calibrated: willans from ...").
std::vector<std::string> fitted_summary(const nlohmann::json& document);

}  // namespace lab2road
