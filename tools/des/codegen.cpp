// des codegen: a deterministic supervisor as a C99 module or an IEC 61131-3 Structured
// Text function block, or with --formation a scenario's whole on-board controller as
// C99, written into a directory.

#include <filesystem>
#include <iostream>
#include <memory>

#include "abstraction/codegen/formation_codegen.h"
#include "abstraction/model/formation_design.h"
#include "abstraction/model/scenario.h"
#include "command.h"
#include "des/codegen/codegen.h"
#include "des/codegen/codegen_names.h"
#include "des/support/error.h"

namespace des::cli {

namespace {
struct CodegenArgs {
  std::string input, formation, lang, output, name, format;
};

std::vector<GeneratedFile> supervisor_files(const CodegenArgs& args) {
  const Automaton supervisor = read_automata({args.input}, args.format).front();
  const std::string stem = std::filesystem::path(args.input).stem().string();
  const std::string name = !args.name.empty()     ? args.name
                           : args.input == kStdio ? supervisor.name()
                                                  : stem;
  const std::string prefix = module_prefix(name);
  return args.lang == "c" ? generate_c(supervisor, prefix) : generate_st(supervisor, prefix);
}

std::vector<GeneratedFile> formation_files(const CodegenArgs& args) {
  if (args.lang != "c")
    throw ModelError("--lang: '" + args.lang +
                     "' is not available with --formation; the on-board controller is C99 only "
                     "(--lang c)");
  const abstraction::FormationModel model(abstraction::read_scenario_file(args.formation));
  return abstraction::generate_formation_c(model, abstraction::design_supervisor(model).supervisor);
}
}  // namespace

Subcommand add_codegen(CLI::App& parent) {
  auto args = std::make_shared<CodegenArgs>();
  CLI::App* app = parent.add_subcommand(
      "codegen",
      "Code that runs a deterministic supervisor (C99 module or Structured Text block), or "
      "with --formation a scenario's on-board controller (C99)");
  CLI::Option* input =
      app->add_option("supervisor", args->input, "Supervisor (.json, .gen, .ads or .fsm; - for stdin)")
          ->check(input_file());
  CLI::Option* formation =
      app->add_option("--formation", args->formation,
                      "Scenario whose whole on-board controller (formation.h, formation.c, "
                      "formation_loop.h, formation_loop.c) is generated, under its synthesised "
                      "supervisor")
          ->check(CLI::ExistingFile);
  input->excludes(formation);
  app->add_option("--lang", args->lang, "c: PREFIX.h and PREFIX.c; st: PREFIX.st")
      ->required()
      ->check(CLI::IsMember({"c", "st"}));
  app->add_option("-o,--output", args->output,
                  "Directory for the files (created; an existing one may hold only earlier "
                  "generated files)")
      ->required();
  app->add_option("--name", args->name,
                  "Prefix of the generated identifiers and files, mangled (default: the "
                  "supervisor file's stem, or the automaton's name for -)")
      ->excludes(formation);
  add_format_option(*app, args->format, Stdio::input);
  app->get_option("--format")->excludes(formation);
  app->callback([input, formation] {
    if (input->count() + formation->count() == 0)
      throw CLI::RequiredError("SUPERVISOR or --formation SCENARIO");
  });
  return {app, [args] {
            const std::vector<GeneratedFile> files =
                args->formation.empty() ? supervisor_files(*args) : formation_files(*args);
            write_generated_files(args->output, files);
            for (const GeneratedFile& file : files)
              std::cout << (std::filesystem::path(args->output) / file.name).string() << '\n';
            return kSuccess;
          }};
}

}  // namespace des::cli
