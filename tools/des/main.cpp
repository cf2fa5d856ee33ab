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
                                            add_condat(app),  add_info(app)};
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    const int code = app.exit(e);
    return code == 0 ? kSuccess : kInputError;
  }
  for (const Subcommand& sub : subcommands)
    if (sub.app->parsed()) return guarded(sub.run);
  return kInputError;
}
