#include "command.h"

#include <sys/resource.h>

#include <algorithm>
#include <iostream>
#include <new>
#include <stdexcept>
#include <string>
#include <system_error>

#include "des/support/error.h"

namespace des::cli {

namespace {

int input_error(const std::string& message) {
  std::cerr << "des: error: " << message << '\n';
  return kInputError;
}

int stopped(const std::string& message) {
  std::cerr << "des: stopped: " << message << '\n';
  return kResourceLimit;
}

// nlohmann prefixes its messages with "[json.exception.type_error.302] ", an id that
// means nothing to users.
std::string without_json_id(const std::string& message) {
  if (message.rfind("[json.exception.", 0) != 0) return message;
  const std::size_t close = message.find("] ");
  return close == std::string::npos ? message : message.substr(close + 2);
}

// The errors of the system that mean "not enough of something", not "bad input".
bool is_resource_shortage(const std::error_code& code) {
  return code == std::errc::not_enough_memory ||
         code == std::errc::resource_unavailable_try_again ||
         code == std::errc::too_many_files_open ||
         code == std::errc::too_many_files_open_in_system;
}

}  // namespace

int guarded(const Runner& body) {
  try {
    return body();
  } catch (const InputError& e) {
    return input_error(e.what());
  } catch (const ModelError& e) {
    return input_error(e.what());
  } catch (const ResourceLimit& e) {
    return stopped(e.what());
  } catch (const std::bad_alloc&) {
    return stopped("out of memory (bound the work with --max-states)");
  } catch (const std::length_error& e) {
    // A container asked for more elements than it can address.
    return stopped(std::string("out of memory: ") + e.what() + " (bound the work with --max-states)");
  } catch (const std::system_error& e) {
    if (is_resource_shortage(e.code())) return stopped(e.what());
    return input_error(e.what());
  } catch (const std::exception& e) {
    // Whatever a library throws on input it cannot take: nlohmann's exceptions,
    // std::out_of_range and std::invalid_argument from conversions.
    return input_error(without_json_id(e.what()));
  } catch (...) {
    return input_error("failed with an exception of unknown type");
  }
}

CLI::Validator input_file() {
  return CLI::Validator(
      [](std::string& path) { return path == kStdio ? std::string() : CLI::ExistingFile(path); },
      "FILE or -");
}

void add_format_option(CLI::App& app, std::string& value, Stdio use) {
  const std::string input =
      "Format of standard input - (json, gen, ads or fsm; default: sniffed, { means JSON, "
      "anything else .gen)";
  app.add_option("--format", value,
                 use == Stdio::input ? input
                                     : input + " and of standard output -o - (default: JSON)")
      ->check(CLI::IsMember({"json", "gen", "ads", "fsm"}));
}

AutomatonFileFormat parse_format(const std::string& value) {
  if (value == "json") return AutomatonFileFormat::json;
  if (value == "gen") return AutomatonFileFormat::gen;
  if (value == "ads") return AutomatonFileFormat::ads;
  if (value == "fsm") return AutomatonFileFormat::fsm;
  return AutomatonFileFormat::unknown;
}

CLI::Option* add_list_option(CLI::App& app, const std::string& name,
                             std::vector<std::string>& values, const std::string& description) {
  return app.add_option(name, values, description)->delimiter(',')->allow_extra_args(false);
}

void add_supervision_options(CLI::App& app, std::vector<std::string>& plants,
                             std::string& supervisor, std::vector<std::string>& controllable) {
  add_list_option(app, "--plant", plants, "Plant components (comma-separated, repeatable)")
      ->required()
      ->check(input_file());
  app.add_option("--supervisor", supervisor, "Supervisor")->required()->check(input_file());
  add_list_option(app, "--controllable", controllable,
                  "Exactly these events are controllable (comma-separated, repeatable)");
}

Supervision read_supervision(const std::vector<std::string>& plants,
                             const std::string& supervisor, const std::string& format) {
  std::vector<std::string> paths = plants;
  paths.push_back(supervisor);
  Supervision read;
  read.plants = read_automata(paths, format);
  read.supervisor = std::move(read.plants.back());
  read.plants.pop_back();
  return read;
}

EventOverrides event_overrides(const std::vector<std::string>& controllable,
                               const std::vector<std::string>* observable) {
  EventOverrides overrides;
  overrides.controllable_source = "--controllable";
  overrides.observable_source = "--observable";
  if (!controllable.empty()) overrides.controllable = controllable;
  if (observable) {
    overrides.observable.emplace();
    for (const std::string& name : *observable)
      if (!name.empty()) overrides.observable->push_back(name);
  }
  return overrides;
}

std::string input_name(const std::string& path) { return path == kStdio ? kStdinName : path; }

std::vector<Automaton> read_automata(const std::vector<std::string>& paths,
                                     const std::string& format) {
  if (std::count(paths.begin(), paths.end(), kStdio) > 1)
    throw InputError(kStdinName, "", "standard input (-) can be only one of the inputs");
  std::vector<Automaton> automata;
  automata.reserve(paths.size());
  for (const std::string& path : paths) {
    const bool from_stdin = path == kStdio;
    automata.push_back(from_stdin ? read_automaton(std::cin, kStdinName, parse_format(format))
                                  : read_automaton_file(path));
    warn_if_no_initial_state(automata.back(), from_stdin ? kStdinName : path);
  }
  return automata;
}

void warn_if_no_initial_state(const Automaton& automaton, const std::string& where) {
  // Valid input, but every result built from it is empty or vacuous, which is rarely meant.
  if (automaton.initial_states().empty())
    std::cerr << "des: warning: " << where << ": no initial state, so its languages are empty\n";
}


void write_result(const std::string& path, const Automaton& automaton,
                  const JsonWriteOptions& options, const std::string& format) {
  if (path == kStdio) {
    const AutomatonFileFormat named = parse_format(format);
    write_automaton(std::cout, automaton,
                    named == AutomatonFileFormat::unknown ? AutomatonFileFormat::json : named,
                    options);
    std::cout.flush();
  } else {
    write_automaton_file(path, automaton, options);
  }
}

StateNaming parse_naming(const std::string& value) {
  if (value == "always") return StateNaming::always;
  if (value == "never") return StateNaming::never;
  return StateNaming::automatic;
}

void add_max_states_option(CLI::App& app, std::size_t& value, const std::string& description) {
  app.add_option("--max-states", value, description)->check(CLI::NonNegativeNumber);
}

void add_engine_options(CLI::App& app, EngineSettings& args) {
  app.add_option("--engine", args.engine,
                 "explicit (states), symbolic (BDDs), or auto: synth explores explicitly up to "
                 "4096 product states, then starts over symbolically; check goes symbolic when "
                 "the product of the components' state counts exceeds 2^26")
      ->check(CLI::IsMember({"explicit", "symbolic", "auto"}))
      ->capture_default_str();
  app.add_option("--bdd-order", args.order,
                 "Symbolic engine: component order, given (input order) or force (FORCE heuristic)")
      ->check(CLI::IsMember({"given", "force"}))
      ->capture_default_str();
  app.add_option("--bdd-schedule", args.schedule,
                 "Symbolic engine: image schedule, chaining or breadth-first")
      ->check(CLI::IsMember({"chaining", "breadth-first"}))
      ->capture_default_str();
  app.add_flag("--bdd-reorder", args.reorder,
               "Symbolic engine: dynamic reordering (sifting of components) as the table grows");
  app.add_option("--bdd-nodes", args.max_nodes,
                 "Symbolic engine: most BDD nodes (0: 2^25, under 1 GiB); beyond it exit 3")
      ->check(CLI::NonNegativeNumber)
      ->capture_default_str();
}

void add_naming_option(CLI::App& app, std::string& value) {
  app.add_option("--names", value,
                 "State names of the result: auto (names up to 100000 states), always, never")
      ->check(CLI::IsMember({"auto", "always", "never"}))
      ->capture_default_str();
}

double peak_rss_mib() {
  rusage usage{};
  getrusage(RUSAGE_SELF, &usage);
  return static_cast<double>(usage.ru_maxrss) / 1024.0;  // ru_maxrss is in KiB on Linux
}

void print_stats_line(nlohmann::json stats, const Stopwatch& clock, const char* stage, double stage_ms) {
  if (stage) stats[stage] = stage_ms;
  stats["time_ms"] = clock.elapsed_ms();
  stats["peak_rss_mib"] = peak_rss_mib();
  std::cout << stats.dump() << '\n';
}

}  // namespace des::cli
