// Time series as CSV, for spreadsheets and plotting scripts.
#pragma once
#include <map>
#include <string>

#include "api/simulation.hpp"

namespace sphlua {

// Long format, one row per sample: header `series,t,value`, series in name
// order, samples in recorded order. Long format because series recorded by
// different hooks have different times. Names that need it are quoted
// (RFC 4180); numbers are written with 17 significant digits so they read
// back bit-exact. Written atomically (write_text_atomic). Throws
// std::invalid_argument if a series has t and value of different lengths,
// std::runtime_error naming the path if the file cannot be written.
void write_series_csv(const std::string& path, const std::map<std::string, Series>& series);

// The CSV text itself (what write_series_csv writes).
std::string series_csv_text(const std::map<std::string, Series>& series);

}  // namespace sphlua
