#include "command.h"

#include <sys/resource.h>

#include <iostream>

#include "des/automaton_io.h"
#include "des/error.h"

namespace des::cli {

int guarded(const Runner& body) {
  try {
    return body();
  } catch (const InputError& e) {
    std::cerr << "des: error: " << e.what() << '\n';
    return kInputError;
  } catch (const ModelError& e) {
    std::cerr << "des: error: " << e.what() << '\n';
    return kInputError;
  } catch (const ResourceLimit& e) {
    std::cerr << "des: stopped: " << e.what() << '\n';
    return kResourceLimit;
  } catch (const std::bad_alloc&) {
    std::cerr << "des: stopped: out of memory (bound the work with --max-states)\n";
    return kResourceLimit;
  }
}

std::vector<Automaton> read_automata(const std::vector<std::string>& paths) {
  std::vector<Automaton> automata;
  automata.reserve(paths.size());
  for (const std::string& path : paths) {
    automata.push_back(read_automaton_file(path));
    warn_if_no_initial_state(automata.back(), path);
  }
  return automata;
}

void warn_if_no_initial_state(const Automaton& automaton, const std::string& where) {
  // Valid input, but every result built from it is empty or vacuous, which is rarely meant.
  if (automaton.initial_states().empty())
    std::cerr << "des: warning: " << where << ": no initial state, so its languages are empty\n";
}

std::vector<const Automaton*> pointers(const std::vector<Automaton>& automata) {
  std::vector<const Automaton*> result;
  for (const Automaton& a : automata) result.push_back(&a);
  return result;
}

void write_result(const std::string& path, const Automaton& automaton,
                  const JsonWriteOptions& options) {
  if (path == "-") {
    write_automaton_json(std::cout, automaton, options);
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

void add_naming_option(CLI::App& app, std::string& value) {
  app.add_option("--names", value,
                 "State names of the result: auto (names up to 100000 states), always, never")
      ->check(CLI::IsMember({"auto", "always", "never"}))
      ->capture_default_str();
}

void set_controllable(Alphabet& alphabet, const std::vector<std::string>& events) {
  for (const std::string& name : events)
    if (!alphabet.contains(name))
      throw InputError("--controllable", "", "event '" + name + "' occurs in no input");
  for (EventId e = 0; e < alphabet.size(); ++e) alphabet[e].control = Control::uncontrollable;
  for (const std::string& name : events) alphabet[alphabet.find(name)].control = Control::controllable;
}

double peak_rss_mib() {
  rusage usage{};
  getrusage(RUSAGE_SELF, &usage);
  return static_cast<double>(usage.ru_maxrss) / 1024.0;  // ru_maxrss is in KiB on Linux
}

}  // namespace des::cli
