#pragma once
// des synth's workflow, shared by the des command and the Python module: one request
// (plants, specs, engine, observation, modular, minimize, reduce, bounds) carried out by
// supcon, symbolic_supcon, supcon_observed or modular_supcon and the nonconflict check of
// their local supervisors, with the policy of `auto` and the default bounds in one place.
// The cost is the chosen engine's (docs/benchmarks.md).

#include <cstddef>
#include <functional>
#include <iosfwd>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "des/checks/nonconflict.h"
#include "des/checks/supervision.h"
#include "des/core/automaton.h"
#include "des/core/composition.h"
#include "des/io/synthesis_problem.h"
#include "des/symbolic/engine_choice.h"
#include "des/symbolic/symbolic_supcon.h"
#include "des/synthesis/modular_synthesis.h"
#include "des/synthesis/control_data.h"
#include "des/synthesis/observation_synthesis.h"
#include "des/synthesis/supcon.h"
#include "des/synthesis/supervisor_reduction.h"

namespace des {

/// With the symbolic engine, the supervisor becomes an automaton only up to this many
/// states when max_states does not say (10^7).
inline constexpr std::size_t kDefaultExplicitStates = 10000000;
/// `auto` runs the explicit engine up to this many product states, then starts over
/// symbolically: below it the explicit engine is the faster one (docs/benchmarks.md).
inline constexpr std::size_t kAutoExplicitStates = 4096;

/// How refusals name the request's settings: the command names its flags, Python its
/// keywords.
struct SynthesisNames {
  std::string observation = "observation", observable = "observable", guards = "guards",
              modular = "modular", closed = "closed", reduce = "reduce", specs = "specs",
              engine = "engine", symbolic = "the symbolic engine";
  /// The file (or argument) whose "/forbidden" patterns a refusal points at.
  std::string forbidden = "forbidden";
};

struct SynthesisRequest {
  std::vector<const Automaton*> plants, specs;
  /// Composed plant states no supervisor may reach (monolithic, not with observation).
  std::vector<ForbiddenStates> forbidden;
  /// The controllable events (and, with observation, the observable ones) in force.
  EventOverrides events;
  bool closed = false;  // prefix-closed: controllable, blocking allowed
  /// Synthesis under partial observation (explicit, monolithic).
  std::optional<Observation> observation;
  /// Local modular synthesis: one supervisor per spec, then their nonconflict check
  /// (whose engine `engine` chooses; the local supervisors are explicit ones).
  bool modular = false;
  unsigned threads = 1;  // of modular synthesis; 0: one per core
  bool minimize = false;
  bool reduce = false;  // monolithic: the reduced supervisor (des reduce) is the result
  /// 0: none. Bounds the explicit products (ResourceLimit beyond); with the symbolic
  /// engine, the states of the supervisor as an automaton (kDefaultExplicitStates when 0).
  std::size_t max_states = 0;
  EngineChoice engine;
  /// Guards wanted: the symbolic engine runs, whatever `engine` says.
  bool guards = false;
  /// The supervisor wanted as an automaton; else (symbolic) guards or statistics only.
  bool automaton = true;
  /// The plant's size for the statistics (one more exploration of the plant alone;
  /// under observation the synthesis has it anyway).
  bool plant_size = true;
  StateNaming naming = StateNaming::automatic;
  /// Modular: called once the local supervisors are made, before their check (the
  /// command's synthesis_ms ends there).
  std::function<void()> locals_made;
  SynthesisNames names;
};

struct SynthesisResult {
  /// The events of plants and specs with the attributes in force.
  Alphabet alphabet;
  /// Monolithic: the supervisor as an automaton (minimised, reduced as asked), when
  /// wanted or the explicit engine made it.
  std::optional<Automaton> supervisor;
  /// Which engine made it, with its statistics (the explicit engine's supervisor moved
  /// into `supervisor`); the symbolic result keeps its guards.
  std::optional<SupconStats> explicit_stats;
  std::optional<SymbolicSupconResult> symbolic;
  std::optional<ObservationSynthesisStats> observed_stats;
  Observation observation = Observation::normal;  // with observed_stats
  /// With reduce: the reduction, whose `supervisor` is the unreduced one and whose
  /// `disabled` is the reduced one's control data.
  std::optional<ReductionResult> reduction;
  /// Modular: the local supervisors and the nonconflict of the whole.
  std::vector<LocalSupervisor> locals;
  NonconflictResult nonconflict;
  /// Exact, in decimal (the symbolic engine counts beyond 2^64); empty unless asked, and
  /// under observation, whose statistics have the plant's states.
  std::string plant_states, plant_transitions;
  /// The symbolic engine's variable order, by component name, top first.
  std::vector<std::string> bdd_order;
  /// What the front end says beside the result: auto's choice of engine.
  std::string engine_note;
  /// The supervisor is empty (monolithic).
  bool empty = false;
};

/// The request of a problem: its components (pointers into `problem`, which must outlive
/// the request), forbidden states, controllable events and options.
SynthesisRequest synthesis_request(const SynthesisProblem& problem);

/// Carries the request out. InputError naming the setting at fault (request.names) for a
/// combination no engine offers: observation with modular synthesis, another engine,
/// guards or forbidden states; observable events without observation; guards with the
/// explicit engine or modular synthesis; modular synthesis without specifications or with
/// closed, reduce or forbidden states.
SynthesisResult synthesize(const SynthesisRequest& request);

/// The plants, then the specs: the components the symbolic engine's guards and order name.
std::vector<const Automaton*> synthesis_components(const SynthesisRequest& request);

/// What each state of the monolithic supervisor disables of the controllable events, for
/// DOT: a reduced supervisor runs strings the plant cannot, so its reduction says; any
/// other is compared with the plants under the request's attributes (control_data).
ControlData supervisor_control_data(const SynthesisResult& result, const SynthesisRequest& request);

/// The supervisor as Graphviz DOT with its disabled events (des synth --dot).
void write_supervisor_dot(std::ostream& out, const SynthesisResult& result,
                          const SynthesisRequest& request);

/// The symbolic supervisor's guards as JSON (des synth --guards) and as DOT (--guards-dot);
/// InputError when the symbolic engine did not run.
void write_supervisor_guards(std::ostream& out, const SynthesisResult& result,
                             const SynthesisRequest& request);
void write_supervisor_guards_dot(std::ostream& out, const SynthesisResult& result);

/// "nonconflicting", "conflicting" or "unknown".
const char* conflict_verdict_name(ConflictVerdict verdict);

/// The statistics of des synth --stats without its times and memory (synthesis_ms,
/// time_ms, peak_rss_mib): sizes of the plant, the product, the supervisor, the engine's
/// own; for modular synthesis the local supervisors and the nonconflict verdict with its
/// conflicting subset named "plant NAME" and "supervisor SPEC". Counts of the symbolic
/// engine are numbers below 2^53 and decimal strings beyond.
nlohmann::json to_json(const SynthesisResult& result, const SynthesisRequest& request);

/// Modular: one entry per local supervisor for the manifest of des synth --modular, in
/// spec order, each {"spec", "file" (files[s], as the caller named it), "plants" (its
/// local plant's component names), "states", "transitions", "product_states"}.
nlohmann::json local_supervisors_json(const SynthesisResult& result, const SynthesisRequest& request,
                                      const std::vector<std::string>& files);

}  // namespace des
