// The CLI's subcommands; each file apps/cmd_*.cpp registers one.
#pragma once

#include <CLI/CLI.hpp>

void register_curvature_command(CLI::App& app);
void register_generate_command(CLI::App& app);
void register_demo_command(CLI::App& app);
void register_study_command(CLI::App& app);
void register_ridges_command(CLI::App& app);
void register_view_command(CLI::App& app);
// `polysurf` and its subcommands curve, turning; returns it so more subcommands can attach.
CLI::App* register_polysurf_command(CLI::App& app);
// `polysurf plot` (cmd_polysurf_plot.cpp), attached to the `polysurf` subcommand.
void register_polysurf_plot_command(CLI::App* polysurf);
// `polysurf umbilics` (cmd_polysurf_umbilics.cpp), attached to the `polysurf` subcommand.
void register_polysurf_umbilics_command(CLI::App* polysurf);
void register_polysurf_study_command(CLI::App* polysurf);
// `polysurf topology` (cmd_polysurf_topology.cpp): the certified graph of the ridge curve.
void register_polysurf_topology_command(CLI::App* polysurf);

#include <jetridge/mesh.hpp>

#include <cstdint>
#include <string>

// A grid mesh of one of the built-in height fields (cmd_generate.cpp); n = 0 for its default resolution.
jetridge::TriMesh generate_height_field(const std::string& name, int n, double perturbation, std::uint64_t seed);
