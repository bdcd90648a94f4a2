// The short human-readable summary printed after a run.
#pragma once

#include <jetridge/differential_quantities.hpp>

#include <cstdio>
#include <span>
#include <string>

struct RunSummary {
  std::string input, output;
  std::size_t vertices = 0, faces = 0;
  bool point_cloud = false;  // neighbourhoods are k nearest neighbours, not rings
  double read_s = 0, fit_s = 0, write_s = 0;
  jetridge::EstimateOptions options;
};

void print_summary(std::FILE* out, const RunSummary& s, std::span<const jetridge::MongeForm> q);
