// des convert: between JSON, libFAUDES .gen, TCT .ads, UMDES .fsm and Graphviz DOT, chosen by extension.

#include <memory>

#include "command.h"

namespace des::cli {

namespace {
struct ConvertArgs {
  std::string input, output, format;
  bool compact = false;
};
}  // namespace

Subcommand add_convert(CLI::App& parent) {
  auto args = std::make_shared<ConvertArgs>();
  CLI::App* app = parent.add_subcommand("convert", "Convert IN to OUT by extension (.json, .gen, .ads, .fsm, .dot)");
  app->add_option("input", args->input, "Input (.json, .gen, .ads or .fsm; - for stdin)")->required()->check(input_file());
  app->add_option("output", args->output, "Output (.json, .gen, .ads, .fsm, .dot; - for stdout)")->required();
  add_format_option(*app, args->format, Stdio::input_and_output);
  app->add_flag("--compact", args->compact, "JSON: integer state ids instead of names");
  return {app, [args] {
            JsonWriteOptions options;
            options.state_names = !args->compact;
            write_result(args->output, read_automata({args->input}, args->format).front(), options,
                         args->format);
            return kSuccess;
          }};
}

}  // namespace des::cli
