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

// Vertices whose fit gave finite k1, k2.
std::size_t fitted_vertices(std::span<const jetridge::MongeForm> q);

void print_summary(std::FILE* out, const RunSummary& s, std::span<const jetridge::MongeForm> q);

// The one place the CLI prints a warning: "jetridge COMMAND: warning [ID]: text" on stderr, ID from
// jetridge/warnings.hpp (docs/warnings.md says what each means and what to do).
void print_warning(const char* command, const std::string& warning);
