// Writers of a symbolic supervisor's guards, JSON and DOT (see des/io/guards_format.h).

#include "des/io/guards_format.h"

#include <ostream>
#include <string>

#include <nlohmann/json.hpp>

#include "des/io/dot_format.h"

namespace des {

void write_guards_json(std::ostream& out, const SymbolicSupervisor& supervisor,
                       const std::vector<const Automaton*>& components) {
  nlohmann::json file = {{"format", "des-guards"}, {"version", 1}};
  nlohmann::json& list = file["components"] = nlohmann::json::array();
  for (std::size_t c = 0; c < components.size(); ++c) {
    const Automaton& a = *components[c];
    nlohmann::json component = {{"name", a.name()},
                                {"role", c < supervisor.num_plants ? "plant" : "spec"},
                                {"states", a.num_states()}};
    if (a.has_state_names()) component["state_names"] = a.state_names();
    list.push_back(std::move(component));
  }
  nlohmann::json& variables = file["variables"] = nlohmann::json::array();
  for (const DecisionDiagram::Variable& v : supervisor.diagram.variables)
    variables.push_back({{"component", v.component}, {"bit", v.bit}});
  nlohmann::json& nodes = file["nodes"] = nlohmann::json::array();
  for (const DecisionDiagram::Node& n : supervisor.diagram.nodes)
    nodes.push_back({n.variable, n.low, n.high});
  file["supervisor"] = supervisor.states;
  nlohmann::json& guards = file["guards"] = nlohmann::json::object();
  for (const SymbolicSupervisor::Guard& g : supervisor.guards)
    guards[supervisor.alphabet[g.event].name] = g.root;
  out << file.dump() << '\n';
}

void write_guards_dot(std::ostream& out, const SymbolicSupervisor& supervisor) {
  const DecisionDiagram& d = supervisor.diagram;
  out << "digraph guards {\n  node [shape=circle];\n"
         "  n0 [shape=box, label=\"0\"];\n  n1 [shape=box, label=\"1\"];\n";
  for (std::size_t i = 0; i < d.nodes.size(); ++i) {
    const DecisionDiagram::Node& n = d.nodes[i];
    const DecisionDiagram::Variable& v = d.variables[n.variable];
    const std::size_t id = i + 2;
    out << "  n" << id << " [label="
        << dot_quoted(supervisor.component_names[v.component] + "." + std::to_string(v.bit))
        << "];\n  n" << id << " -> n" << n.low << " [style=dashed];\n  n" << id << " -> n"
        << n.high << ";\n";
  }
  const auto root = [&](const std::string& label, std::uint32_t node, std::size_t index) {
    out << "  r" << index << " [shape=plaintext, label=" << dot_quoted(label) << "];\n  r"
        << index << " -> n" << node << ";\n";
  };
  root("supervisor states", supervisor.states, 0);
  for (std::size_t g = 0; g < supervisor.guards.size(); ++g)
    root(supervisor.alphabet[supervisor.guards[g].event].name, supervisor.guards[g].root, g + 1);
  out << "}\n";
}

}  // namespace des
