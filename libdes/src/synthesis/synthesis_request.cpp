// des synth's workflow: the engine the request and the auto policy choose, then
// minimisation and reduction of the one supervisor, or the local supervisors and their
// nonconflict check; and the statistics both front ends report.

#include "des/synthesis/synthesis_request.h"

#include <utility>

#include "des/io/dot_format.h"
#include "des/io/guards_format.h"
#include "des/operations/minimize.h"
#include "des/operations/synchronous_product.h"
#include "des/support/error.h"

namespace des {

namespace {

// Minimisation keeps the supervisor's name, which names it in files and reports.
void minimize_named(Automaton& supervisor) {
  if (supervisor.num_states() == 0) return;
  std::string name = supervisor.name();
  supervisor = minimize(supervisor);
  supervisor.set_name(std::move(name));
}

Alphabet request_alphabet(const SynthesisRequest& request) {
  Alphabet alphabet = union_alphabet(synthesis_components(request));
  if (request.events.controllable)
    set_controllable(alphabet, *request.events.controllable, request.events.controllable_source);
  if (request.events.observable)
    set_observable(alphabet, *request.events.observable, request.events.observable_source);
  return alphabet;
}

void synthesize_modular(const SynthesisRequest& request, const Alphabet& alphabet,
                        SynthesisResult& result) {
  ModularOptions options;
  options.max_states = request.max_states;
  options.naming = request.naming;
  options.alphabet = &alphabet;
  options.threads = request.threads;
  result.locals = modular_supcon(request.plants, request.specs, options);
  if (request.minimize)
    for (LocalSupervisor& local : result.locals) minimize_named(local.supervisor);
  if (request.locals_made) request.locals_made();
  // Jointly optimal iff nonconflicting (de Queiroz & Cury 2000): the whole plant with
  // every local supervisor must be nonblocking.
  std::vector<const Automaton*> closed_loop = request.plants;
  for (const LocalSupervisor& local : result.locals) closed_loop.push_back(&local.supervisor);
  NonconflictOptions check;
  check.max_states = request.max_states;
  // The engine chooses the check's only. Symbolic (or auto on a large product) decides
  // on BDDs first; otherwise the symbolic step still decides what the explicit and
  // compositional checks leave open.
  if (use_symbolic(request.engine.engine, closed_loop, &result.engine_note))
    check.engines = NonconflictEngines::symbolic_first;
  check.symbolic = request.engine.symbolic;
  result.nonconflict = check_nonconflict(closed_loop, check);
}

void synthesize_monolithic(const SynthesisRequest& request, const Alphabet& alphabet,
                           SynthesisResult& result) {
  bool symbolic = request.guards || request.engine.engine == Engine::symbolic;
  if (request.observation) {
    ObservationSynthesisOptions options;
    options.observation = *request.observation;
    options.prefix_closed = request.closed;
    options.max_states = request.max_states;
    options.naming = request.naming;
    options.alphabet = &alphabet;
    ObservationSynthesisResult observed = supcon_observed(request.plants, request.specs, options);
    result.supervisor = std::move(observed.supervisor);
    result.observed_stats = observed.stats;
    result.observation = *request.observation;
  } else if (!symbolic) {
    SupconOptions options;
    options.prefix_closed = request.closed;
    options.max_states = request.max_states;
    options.naming = request.naming;
    options.alphabet = &alphabet;
    options.forbidden = request.forbidden;
    // auto: the explicit engine while the product stays small, where it is the faster
    // one; beyond that the symbolic engine starts over.
    const bool trial = request.engine.engine == Engine::automatic &&
                       (request.max_states == 0 || request.max_states > kAutoExplicitStates);
    if (trial) options.max_states = kAutoExplicitStates;
    try {
      SupconResult made = supcon(request.plants, request.specs, options);
      result.supervisor = std::move(made.supervisor);
      result.explicit_stats = made.stats;
    } catch (const ResourceLimit&) {
      if (!trial) throw;
      result.engine_note = "the product passed " + std::to_string(kAutoExplicitStates) +
                           " states: the symbolic engine takes over";
      symbolic = true;
    }
  }
  if (symbolic) {
    SymbolicSupconOptions options;
    options.prefix_closed = request.closed;
    options.alphabet = &alphabet;
    options.forbidden = request.forbidden;
    options.engine = request.engine.symbolic;
    options.naming = request.naming;
    const std::size_t limit = request.max_states != 0 ? request.max_states : kDefaultExplicitStates;
    options.explicit_states = request.automaton ? limit : 0;
    result.symbolic = symbolic_supcon(request.plants, request.specs, options);
    if (request.automaton && !result.symbolic->explicit_supervisor)
      throw ResourceLimit("the supervisor has " + result.symbolic->stats.states +
                          " states, more than the " + std::to_string(limit) +
                          " allowed as an automaton (the state bound): write it as guards (des synth "
                          "--guards FILE, without -o)");
    if (request.automaton) result.supervisor = std::move(*result.symbolic->explicit_supervisor);
    result.symbolic->explicit_supervisor.reset();
    const std::vector<const Automaton*> components = synthesis_components(request);
    for (std::size_t c : result.symbolic->stats.order) result.bdd_order.push_back(components[c]->name());
  }
  if (request.minimize && result.supervisor) minimize_named(*result.supervisor);
  if (request.reduce && result.supervisor) {
    ReductionOptions reduction;
    reduction.max_states = request.max_states;
    reduction.alphabet = &alphabet;
    result.reduction = reduce_supervisor(request.plants, *result.supervisor, reduction);
    std::swap(*result.supervisor, result.reduction->supervisor);  // the original stays for the stats
  }
  result.empty = result.symbolic ? result.symbolic->empty : result.supervisor->num_states() == 0;
  if (!request.plant_size) return;
  if (result.symbolic) {
    const SymbolicProductSize size = symbolic_product_size(request.plants, request.engine.symbolic);
    result.plant_states = size.states;
    result.plant_transitions = size.transitions;
  } else if (result.explicit_stats) {
    const ProductSize size = product_size(request.plants, request.max_states);
    result.plant_states = std::to_string(size.states);
    result.plant_transitions = std::to_string(size.transitions);
  }
}

// An exact count given in decimal, as JSON: a number below 2^53, else the string.
nlohmann::json count_json(const std::string& decimal) {
  // 2^53 = 9007199254740992 has 16 digits.
  if (decimal.size() < 16 || (decimal.size() == 16 && decimal <= "9007199254740992"))
    return std::stoull(decimal);
  return decimal;
}

nlohmann::json modular_json(const SynthesisResult& result, const SynthesisRequest& request) {
  const NonconflictResult& verdict = result.nonconflict;
  nlohmann::json stats = {{"supervisors", result.locals.size()},
                          {"local_states", nlohmann::json::array()},
                          {"nonconflict", conflict_verdict_name(verdict.verdict)},
                          {"nonconflict_method", verdict.method},
                          {"largest_check_product", verdict.largest_product},
                          {"bdd_nodes_peak", verdict.bdd_nodes_peak}};
  for (const LocalSupervisor& local : result.locals)
    stats["local_states"].push_back(local.supervisor.num_states());
  if (verdict.verdict == ConflictVerdict::conflicting) {
    stats["witness"] = verdict.witness_known ? nlohmann::json(verdict.detail.witness) : nlohmann::json();
    nlohmann::json subset = nlohmann::json::array();
    for (std::size_t i : verdict.subset)
      subset.push_back(i < request.plants.size()
                           ? "plant " + request.plants[i]->name()
                           : "supervisor " +
                                 request.specs[result.locals[i - request.plants.size()].spec]->name());
    stats["conflicting_subset"] = subset;
  }
  return stats;
}

void check_request(const SynthesisRequest& request) {
  const SynthesisNames& n = request.names;
  if (request.observation) {
    if (request.modular || request.guards || request.engine.engine != Engine::explicit_states)
      throw InputError(n.observation, "", "synthesis under partial observation is explicit and "
                       "monolithic; not with " + n.modular + ", " + n.engine + " or " + n.guards);
    if (!request.forbidden.empty())
      throw InputError(n.forbidden, "/forbidden",
                       "forbidden states are not supported with " + n.observation);
  } else if (request.events.observable) {
    throw InputError(n.observable, "", "applies to synthesis under partial observation (" +
                     n.observation + " normal|relative)");
  }
  if (request.modular) {
    if (request.guards)
      throw InputError(n.modular, "", "local supervisors come from the explicit engine; not with " + n.guards);
    if (request.reduce)
      throw InputError(n.modular, "", n.reduce + " applies to one supervisor; not with " + n.modular);
    if (request.closed)
      throw InputError(n.modular, "", "the local supervisors are nonblocking ones; not with " + n.closed);
    if (!request.forbidden.empty())
      throw InputError(n.forbidden, "/forbidden", "forbidden states need the monolithic synthesis");
    if (request.specs.empty())
      throw InputError(n.modular, "", "no specification: give " + n.specs + " or a problem file");
  }
  if (request.guards && request.engine.engine == Engine::explicit_states)
    throw InputError(n.guards, "", "guards come from the symbolic engine: add " + n.symbolic);
}

}  // namespace

SynthesisRequest synthesis_request(const SynthesisProblem& problem) {
  SynthesisRequest request;
  request.plants = pointers(problem.plants);
  request.specs = pointers(problem.specs);
  request.forbidden = problem.forbidden;
  request.events.controllable = problem.controllable;
  request.closed = problem.closed;
  request.minimize = problem.minimize;
  request.max_states = problem.max_states;
  return request;
}

std::vector<const Automaton*> synthesis_components(const SynthesisRequest& request) {
  std::vector<const Automaton*> components = request.plants;
  components.insert(components.end(), request.specs.begin(), request.specs.end());
  return components;
}

ControlData supervisor_control_data(const SynthesisResult& result, const SynthesisRequest& request) {
  if (!result.supervisor) throw InputError("synthesis", "", "the supervisor was not made as an automaton");
  const Automaton& supervisor = *result.supervisor;
  ControlData data;
  if (result.reduction) {
    for (const std::vector<EventId>& events : result.reduction->disabled) {
      std::vector<EventId>& kept = data.disabled.emplace_back();
      for (EventId e : events)
        if (supervisor.alphabet()[e].controllable()) kept.push_back(e);
    }
    return data;
  }
  // The plant events the request declares controllable are those condat may find disabled.
  const Alphabet& alphabet = result.alphabet;
  std::vector<Automaton> plants;
  for (const Automaton* plant : request.plants) {
    Automaton& controlled = plants.emplace_back(*plant);
    for (EventId e = 0; e < controlled.alphabet().size(); ++e)
      controlled.alphabet()[e].control = alphabet[alphabet.find(controlled.alphabet()[e].name)].control;
  }
  return control_data(pointers(plants), supervisor, request.max_states);
}

void write_supervisor_dot(std::ostream& out, const SynthesisResult& result,
                          const SynthesisRequest& request) {
  const ControlData data = supervisor_control_data(result, request);
  DotOptions options;
  options.disabled = &data.disabled;
  write_dot(out, *result.supervisor, options);
}

void write_supervisor_guards(std::ostream& out, const SynthesisResult& result,
                             const SynthesisRequest& request) {
  if (!result.symbolic) throw InputError("synthesis", "", "guards come from the symbolic engine");
  write_guards_json(out, result.symbolic->supervisor, synthesis_components(request));
}

void write_supervisor_guards_dot(std::ostream& out, const SynthesisResult& result) {
  if (!result.symbolic) throw InputError("synthesis", "", "guards come from the symbolic engine");
  write_guards_dot(out, result.symbolic->supervisor);
}

SynthesisResult synthesize(const SynthesisRequest& request) {
  check_request(request);
  SynthesisResult result;
  result.alphabet = request_alphabet(request);
  if (request.modular)
    synthesize_modular(request, result.alphabet, result);
  else
    synthesize_monolithic(request, result.alphabet, result);
  return result;
}

const char* conflict_verdict_name(ConflictVerdict verdict) {
  switch (verdict) {
    case ConflictVerdict::nonconflicting: return "nonconflicting";
    case ConflictVerdict::conflicting: return "conflicting";
    case ConflictVerdict::unknown: break;
  }
  return "unknown";
}

nlohmann::json to_json(const SynthesisResult& result, const SynthesisRequest& request) {
  if (request.modular) return modular_json(result, request);
  const std::optional<Automaton>& supervisor = result.supervisor;
  // The supervisor the synthesis made, before any reduction.
  const Automaton* made = result.reduction ? &result.reduction->supervisor
                                           : supervisor ? &*supervisor : nullptr;
  nlohmann::json stats;
  if (result.symbolic) {
    const SymbolicSupconStats& s = result.symbolic->stats;
    stats = {{"product_states", count_json(s.product_states)},
             {"product_transitions", count_json(s.product_transitions)},
             {"bad_states", count_json(s.bad_states)},
             {"states", supervisor ? nlohmann::json(supervisor->num_states()) : count_json(s.states)},
             {"transitions", supervisor ? nlohmann::json(supervisor->num_transitions()) : count_json(s.transitions)},
             {"marked", supervisor ? nlohmann::json(supervisor->num_marked()) : count_json(s.marked)},
             {"rounds", s.rounds},
             {"engine", "symbolic"},
             {"reachable_states", count_json(s.product_states)},
             {"supervisor_states", count_json(s.states)},
             {"bdd_nodes_peak", s.bdd_nodes_peak},
             {"bdd_vars", s.bdd_vars},
             {"guard_nodes", s.guard_nodes},
             {"bdd_order", result.bdd_order}};
  } else if (result.observed_stats) {
    const ObservationSynthesisStats& s = *result.observed_stats;
    stats = {{"plant_states", s.plant_states},
             {"product_states", s.product_states},
             {"observer_states", s.observer_states},
             {"estimate_states", s.estimate_states},
             {"states", supervisor->num_states()},
             {"transitions", supervisor->num_transitions()},
             {"marked", supervisor->num_marked()},
             {"rounds", s.rounds},
             {"engine", "explicit"},
             {"observation", result.observation == Observation::normal ? "normal" : "relative"},
             {"supervisor_states", made->num_states()}};
  } else {
    const SupconStats& s = *result.explicit_stats;
    stats = {{"product_states", s.product_states},
             {"product_transitions", s.product_transitions},
             {"bad_states", s.bad_states},
             {"states", supervisor->num_states()},
             {"transitions", supervisor->num_transitions()},
             {"marked", supervisor->num_marked()},
             {"rounds", s.rounds},
             {"engine", "explicit"},
             {"reachable_states", s.product_states},
             {"supervisor_states", made->num_states()}};
  }
  if (!result.plant_states.empty()) stats["plant_states"] = count_json(result.plant_states);
  if (!result.plant_transitions.empty())
    stats["plant_transitions"] = count_json(result.plant_transitions);
  if (result.reduction) stats["unreduced_states"] = result.reduction->supervisor.num_states();
  return stats;
}

nlohmann::json local_supervisors_json(const SynthesisResult& result, const SynthesisRequest& request,
                                      const std::vector<std::string>& files) {
  nlohmann::json entries = nlohmann::json::array();
  for (std::size_t s = 0; s < result.locals.size(); ++s) {
    const LocalSupervisor& local = result.locals[s];
    nlohmann::json plants = nlohmann::json::array();
    for (std::size_t p : local.plants) plants.push_back(request.plants[p]->name());
    entries.push_back({{"spec", request.specs[local.spec]->name()},
                       {"file", files.at(s)},
                       {"plants", std::move(plants)},
                       {"states", local.supervisor.num_states()},
                       {"transitions", local.supervisor.num_transitions()},
                       {"product_states", local.stats.product_states}});
  }
  return entries;
}

}  // namespace des
