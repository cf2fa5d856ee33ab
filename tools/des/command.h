#pragma once
// What every subcommand shares: exit codes, guarded execution, reading inputs, writing
// outputs atomically, and the small parsing helpers of the option values.

#include <chrono>
#include <functional>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>

#include "des/checks/supervision.h"
#include "des/core/automaton.h"
#include "des/io/automaton_io.h"
#include "des/io/automaton_json.h"
#include "des/operations/synchronous_product.h"
#include "des/support/atomic_write.h"
#include "des/symbolic/engine_choice.h"

namespace des::cli {

/// Exit codes, documented in docs/cli.md.
enum ExitCode : int {
  kSuccess = 0,          // done, or the checked property holds
  kPropertyFails = 1,    // des check / des verify: the property does not hold
  kInputError = 2,       // usage error, unreadable or invalid input, impossible request
  kResourceLimit = 3,    // --max-states (or another bound) was reached
};

using Runner = std::function<int()>;

/// A subcommand registers its options on `parent` and returns what runs it.
struct Subcommand {
  CLI::App* app;
  Runner run;
};

Subcommand add_synth(CLI::App& parent);
Subcommand add_compose(CLI::App& parent);
Subcommand add_check(CLI::App& parent);
Subcommand add_minimize(CLI::App& parent);
Subcommand add_project(CLI::App& parent);
Subcommand add_convert(CLI::App& parent);
Subcommand add_condat(CLI::App& parent);
Subcommand add_info(CLI::App& parent);
Subcommand add_abstract(CLI::App& parent);
Subcommand add_simulate(CLI::App& parent);
Subcommand add_run(CLI::App& parent);
Subcommand add_bisim(CLI::App& parent);
Subcommand add_verify(CLI::App& parent);
Subcommand add_plot(CLI::App& parent);
Subcommand add_reduce(CLI::App& parent);
Subcommand add_codegen(CLI::App& parent);
Subcommand add_diagnoser(CLI::App& parent);
Subcommand add_observer(CLI::App& parent);

/// Runs `body`; no exception escapes. Each becomes one line on stderr and an exit code:
/// "des: error: ..." and kInputError, or "des: stopped: ..." and kResourceLimit for
/// bounds reached and memory or other system resources exhausted.
int guarded(const Runner& body);

/// The path that stands for standard input (as an input) or standard output (as an
/// output), and the name messages give standard input.
inline const std::string kStdio = "-";
inline const std::string kStdinName = "<stdin>";

/// An input path option's check: an existing file, or "-".
CLI::Validator input_file();

/// Where a subcommand accepts "-": for its inputs only, or also for its automaton output.
enum class Stdio { input, input_and_output };
/// --format json|gen: the format of "-", standard input (sniffed when not given) and, with
/// Stdio::input_and_output, standard output (JSON when not given).
void add_format_option(CLI::App& app, std::string& value, Stdio use);
/// The format --format names; unknown when it is empty.
AutomatonFileFormat parse_format(const std::string& value);

/// A list option: one comma-separated value per occurrence, repeatable (--keep a,b
/// --keep c), so that it never takes the positionals that follow it.
CLI::Option* add_list_option(CLI::App& app, const std::string& name,
                             std::vector<std::string>& values, const std::string& description);

/// The options of a supervisor checked against a composed plant (check controllable,
/// condat): --plant FILE,... (required), --supervisor FILE (required), --controllable.
void add_supervision_options(CLI::App& app, std::vector<std::string>& plants,
                             std::string& supervisor, std::vector<std::string>& controllable);

/// What those options name, read: the plant components and the supervisor.
struct Supervision {
  std::vector<Automaton> plants;
  Automaton supervisor;
};
Supervision read_supervision(const std::vector<std::string>& plants,
                             const std::string& supervisor, const std::string& format);

/// --controllable and --observable as the library takes them: an empty --controllable
/// keeps the files' attributes; `observable` (when the option was given) names exactly
/// the observable events, empty names skipped, so that "--observable ''" means none.
EventOverrides event_overrides(const std::vector<std::string>& controllable,
                               const std::vector<std::string>* observable = nullptr);

/// How messages name an input: its path, or kStdinName for "-".
std::string input_name(const std::string& path);

/// Reads each path by extension, "-" from standard input in format `format` (--format;
/// sniffed when empty), warning on stderr about automata without initial state. Throws
/// InputError when "-" is given more than once, as standard input can be read only once.
std::vector<Automaton> read_automata(const std::vector<std::string>& paths,
                                     const std::string& format = {});
/// The warning of read_automata, for automata read otherwise; `where` names the source.
void warn_if_no_initial_state(const Automaton& automaton, const std::string& where);

/// Writes to `path` by extension (atomically), or to stdout when `path` is "-": JSON, or
/// the format `format` (--format) names: "gen", "ads" or "fsm".
void write_result(const std::string& path, const Automaton& automaton,
                  const JsonWriteOptions& options = {}, const std::string& format = {});

/// --max-states N (0 = no bound), refusing negative numbers, which would wrap around.
void add_max_states_option(CLI::App& app, std::size_t& value, const std::string& description);

/// --names auto|always|never
StateNaming parse_naming(const std::string& value);
void add_naming_option(CLI::App& app, std::string& value);

/// --engine explicit|symbolic|auto and the symbolic engine's settings (--bdd-order,
/// --bdd-schedule, --bdd-reorder, --bdd-nodes), shared by des synth and des check.
void add_engine_options(CLI::App& app, EngineSettings& settings);

/// Peak resident set size of this process so far, in MiB.
double peak_rss_mib();

class Stopwatch {
 public:
  double elapsed_ms() const {
    return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start_)
        .count();
  }

 private:
  std::chrono::steady_clock::time_point start_ = std::chrono::steady_clock::now();
};

/// Prints a library report's --stats line with what only the process knows: the time of
/// its main stage (`stage`, e.g. "synthesis_ms", when given), its whole time (time_ms)
/// and its peak memory (peak_rss_mib).
void print_stats_line(nlohmann::json stats, const Stopwatch& clock, const char* stage = nullptr,
                      double stage_ms = 0);

}  // namespace des::cli
