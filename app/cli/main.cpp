// tracelab: a lab for the optimisation ladder of a CPU ray tracer.
#include <CLI/CLI.hpp>
#include <cstdio>
#include <exception>
#include <string>

#include "app/cli/bench_command.h"
#include "app/cli/compare_command.h"
#include "app/cli/inspect_command.h"
#include "app/cli/render_command.h"
#include "app/cli/view_command.h"
#include "tracer/base/atomic_file.h"
#include "tracer/base/error.h"

int main(int argc, char** argv) {
  tracer::remove_partial_files_on_signal();  // Ctrl-C mid-write leaves no .partial behind
  CLI::App app{"tracelab: what each optimisation of a ray tracer buys, in speed and correctness"};
  app.require_subcommand(1);
  tracelab::RenderCommand render;
  tracelab::BenchCommand bench;
  tracelab::ViewCommand view;
  tracelab::CompareCommand compare;
  tracelab::InspectCommand inspect;
  CLI::App* view_app = tracelab::add_view_command(app, view);
  CLI::App* render_app = tracelab::add_render_command(app, render);
  CLI::App* bench_app = tracelab::add_bench_command(app, bench);
  CLI::App* compare_app = tracelab::add_compare_command(app, compare);
  CLI::App* inspect_app = tracelab::add_inspect_command(app, inspect);
  app.name("tracelab");
  // No command: the viewer on the bundled scene.
  const char* default_command[] = {argv[0], "view"};
  if (argc == 1) {
    argc = 2;
    argv = const_cast<char**>(default_command);
  }
  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForAllHelp& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    if (argv[1][0] != '-' && app.get_subcommands().empty()) {
      std::string known;
      for (const CLI::App* command : app.get_subcommands([](CLI::App*) { return true; }))
        known += (known.empty() ? "" : ", ") + command->get_name();
      std::fprintf(stderr, "tracelab: error: unknown command '%s' (known: %s)\n", argv[1],
                   known.c_str());
    } else {
      std::fprintf(stderr, "tracelab: error: %s\n", e.what());
    }
    return 2;
  }
  try {
    if (view_app->parsed()) return tracelab::run_view_command(view);
    if (render_app->parsed()) return tracelab::run_render_command(render);
    if (bench_app->parsed()) return tracelab::run_bench_command(bench);
    if (compare_app->parsed()) return tracelab::run_compare_command(compare);
    if (inspect_app->parsed()) return tracelab::run_inspect_command(inspect);
  } catch (const tracer::InputError& e) {
    std::fprintf(stderr, "tracelab: error: %s\n", e.what());
    return 2;
  } catch (const tracer::OutputError& e) {
    std::fprintf(stderr, "tracelab: error: %s\n", e.what());
    return 1;
  } catch (const tracer::RenderError& e) {
    std::fprintf(stderr, "tracelab: render failed: %s\n", e.what());
    return 1;
  } catch (const std::bad_alloc&) {
    std::fprintf(
        stderr, "tracelab: error: out of memory (try a smaller --width/--height or --bvh-depth)\n");
    return 1;
  } catch (const std::exception& e) {  // a bug or a system failure: still one line, no abort
    std::fprintf(stderr, "tracelab: error: %s\n", e.what());
    return 1;
  }
  return 0;
}
