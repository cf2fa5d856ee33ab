// The des command: a dispatcher over one file per subcommand.

#include <iostream>

#include "command.h"

int main(int argc, char** argv) {
  using namespace des::cli;
  CLI::App app{"des: discrete-event systems and supervisory control"};
  app.require_subcommand(1);
  app.set_version_flag("--version", "des 0.1.0");
  const std::vector<Subcommand> subcommands{add_synth(app),   add_compose(app), add_check(app),
                                            add_minimize(app), add_project(app), add_convert(app),
                                            add_condat(app),  add_info(app),    add_bisim(app),
                                            add_abstract(app), add_simulate(app), add_run(app),
                                            add_verify(app),  add_plot(app),    add_reduce(app),
                                            add_codegen(app), add_diagnoser(app), add_observer(app)};
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    const int code = app.exit(e);
    return code == 0 ? kSuccess : kInputError;
  }
  for (const Subcommand& sub : subcommands) {
    if (!sub.app->parsed()) continue;
    const int code = guarded(sub.run);
    // A full disk or a closed pipe must not pass for a complete result.
    std::cout.flush();
    if (!std::cout) {
      std::cerr << "des: error: cannot write to standard output\n";
      return kInputError;
    }
    return code;
  }
  return kInputError;
}
