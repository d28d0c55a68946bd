// What `lab2road run` writes into its output directory, each file atomically:
// edges.csv, vehicles.csv, network.csv, edgedata.xml (SUMO meandata) and summary.json.
#pragma once

#include <filesystem>
#include <nlohmann/json.hpp>

#include "accounting.hpp"

namespace lab2road {

// `summary` carries the run's parameters and counts; totals and `partial` are added here.
void write_run_outputs(const std::filesystem::path& out_dir, const Accounting& accounting, nlohmann::json summary,
                       bool partial);

}  // namespace lab2road
