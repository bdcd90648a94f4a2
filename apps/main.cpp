// jetridge — differential geometry of surfaces: jets, ridges and umbilics.
#include "cli_checks.hpp"
#include "commands.hpp"
#include "huge_pages.hpp"

#include <jetridge/io.hpp>

#include <cstdio>
#include <exception>
#include <new>

int main(int argc, char** argv) {
  reexec_with_huge_pages(argv);
  align_heap_to_huge_page();
  CLI::App app{
      "jetridge: local differential quantities of surfaces by polynomial fitting of osculating jets\n"
      "(normal, principal curvatures and directions, Monge coefficients up to order 4),\n"
      "after M. Pouget's thesis (2005). Run 'jetridge SUBCOMMAND --help' for each subcommand."};
  app.name("jetridge");
  app.require_subcommand(1);
  app.set_version_flag("--version", "jetridge 0.1.0");
  // Parse errors in one line, naming the subcommand (subcommands inherit it: set before they are added).
  app.failure_message(cli_checks::failure_line);
  // Every option with what it accepts, from the definitions below (for the tests; not in --help).
  app.add_flag_callback(
         "--dump-options",
         [&app] {
           std::string out;
           cli_checks::dump_options(app, "jetridge", out);
           std::fputs(out.c_str(), stdout);
           throw CLI::Success();
         },
         "List every option of every subcommand and what it accepts")
      ->group("");
  register_curvature_command(app);
  register_ridges_command(app);
  register_view_command(app);
  register_generate_command(app);
  register_demo_command(app);
  register_study_command(app);
  CLI::App* polysurf = register_polysurf_command(app);
  register_polysurf_plot_command(polysurf);
  register_polysurf_umbilics_command(polysurf);
  register_polysurf_study_command(polysurf);
  register_polysurf_topology_command(polysurf);

  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e) == 0 ? 0 : 1;  // --help, --version: 0; bad options: 1, like every other error
  } catch (const jetridge::InputError& e) {
    std::fprintf(stderr, "jetridge: %s\n", e.what());
    return 1;
  } catch (const std::bad_alloc&) {
    std::fprintf(stderr, "jetridge: out of memory: the input or the options ask for more memory than is available\n");
    return 1;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "jetridge: %s\n", e.what());
    return 1;
  }
  return 0;
}
