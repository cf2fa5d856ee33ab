// des codegen: a deterministic supervisor as a C99 module or an IEC 61131-3 Structured
// Text function block, written into a directory.

#include <filesystem>
#include <iostream>
#include <memory>

#include "command.h"
#include "des/codegen.h"
#include "des/codegen_names.h"

namespace des::cli {

namespace {
struct CodegenArgs {
  std::string input, lang, output, name, format;
};
}  // namespace

Subcommand add_codegen(CLI::App& parent) {
  auto args = std::make_shared<CodegenArgs>();
  CLI::App* app = parent.add_subcommand(
      "codegen", "Code that runs a deterministic supervisor: C99 module or Structured Text block");
  app->add_option("supervisor", args->input, "Supervisor (.json or .gen; - for stdin)")
      ->required()
      ->check(input_file());
  app->add_option("--lang", args->lang, "c: PREFIX.h and PREFIX.c; st: PREFIX.st")
      ->required()
      ->check(CLI::IsMember({"c", "st"}));
  app->add_option("-o,--output", args->output,
                  "Directory for the files (created; an existing one may hold only earlier "
                  "generated files)")
      ->required();
  app->add_option("--name", args->name,
                  "Prefix of the generated identifiers and files, mangled (default: the "
                  "supervisor file's stem, or the automaton's name for -)");
  add_format_option(*app, args->format, Stdio::input);
  return {app, [args] {
            const Automaton supervisor = read_automata({args->input}, args->format).front();
            const std::string name = !args->name.empty() ? args->name
                                     : args->input == kStdio
                                         ? supervisor.name()
                                         : std::filesystem::path(args->input).stem().string();
            const std::string prefix = module_prefix(name);
            const std::vector<GeneratedFile> files = args->lang == "c"
                                                         ? generate_c(supervisor, prefix)
                                                         : generate_st(supervisor, prefix);
            write_generated_files(args->output, files);
            for (const GeneratedFile& file : files)
              std::cout << (std::filesystem::path(args->output) / file.name).string() << '\n';
            return kSuccess;
          }};
}

}  // namespace des::cli
