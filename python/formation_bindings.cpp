// The formation half of the Python module des (docs/python.md): scenarios, their
// certification and abstraction, the closed-loop run and the sampled verifier of
// libabstraction, called as the des command's abstract, run and verify call them. The
// reports are the libraries' own JSON, converted once by to_python.

#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <cstdint>
#include <optional>
#include <string>
#include <utility>

#include "abstraction/certification/certification_report.h"
#include "abstraction/control/controller.h"
#include "abstraction/model/formation_design.h"
#include "abstraction/model/formation_model.h"
#include "abstraction/model/scenario.h"
#include "abstraction/simulation/flight_request.h"
#include "abstraction/simulation/formation_run.h"
#include "abstraction/simulation/run_summary.h"
#include "abstraction/simulation/simulation.h"
#include "abstraction/team/team_model.h"
#include "abstraction/team/team_run.h"
#include "abstraction/team/team_verification.h"
#include "abstraction/verification/campaign.h"
#include "abstraction/verification/verification.h"
#include "bindings.h"
#include "des/checks/supervision.h"
#include "des/support/error.h"
#include "des/support/json_input.h"

namespace des::python {

namespace {

namespace ab = abstraction;

ab::ModelOptions model_options(bool assume_certified) {
  ab::ModelOptions options;
  options.assume_certified = assume_certified;
  return options;
}

// One column of the trajectory per quantity: (n,) for scalars, (n, 2) for vectors.
template <typename Value>
py::array_t<double> column(const ab::SimulationResult& run, Value value) {
  py::array_t<double> array(static_cast<py::ssize_t>(run.samples.size()));
  auto cells = array.mutable_unchecked<1>();
  for (std::size_t k = 0; k < run.samples.size(); ++k)
    cells(static_cast<py::ssize_t>(k)) = value(run.samples[k]);
  return array;
}

template <typename Vector>
py::array_t<double> columns(const ab::SimulationResult& run, Vector vector) {
  py::array_t<double> array({static_cast<py::ssize_t>(run.samples.size()), py::ssize_t{2}});
  auto cells = array.mutable_unchecked<2>();
  for (std::size_t k = 0; k < run.samples.size(); ++k) {
    const ab::Vec2 v = vector(run.samples[k]);
    cells(static_cast<py::ssize_t>(k), 0) = v.x();
    cells(static_cast<py::ssize_t>(k), 1) = v.y();
  }
  return array;
}

// The samples of a run as NumPy arrays, the quantities of the CSV of des simulate:
// regions as ids into Scenario.region_names (-1 beyond the horizon), labels as indices
// into des.LABELS.
py::dict trajectory(const ab::SimulationResult& run) {
  const auto n = static_cast<py::ssize_t>(run.samples.size());
  py::array_t<std::int64_t> region(n), label(n);
  auto regions = region.mutable_unchecked<1>();
  auto labels = label.mutable_unchecked<1>();
  for (py::ssize_t k = 0; k < n; ++k) {
    const ab::Sample& s = run.samples[static_cast<std::size_t>(k)];
    regions(k) = s.region ? static_cast<std::int64_t>(*s.region) : -1;
    labels(k) = static_cast<std::int64_t>(s.label);
  }
  py::dict arrays;
  arrays["t"] = column(run, [](const ab::Sample& s) { return s.t; });
  arrays["leader"] = columns(run, [](const ab::Sample& s) { return s.leader; });
  arrays["follower"] = columns(run, [](const ab::Sample& s) { return s.follower; });
  arrays["relative"] = columns(run, [](const ab::Sample& s) { return s.relative; });
  arrays["r"] = column(run, [](const ab::Sample& s) { return s.r; });
  arrays["theta"] = column(run, [](const ab::Sample& s) { return s.theta; });
  arrays["region"] = region;
  arrays["label"] = label;
  arrays["u"] = columns(run, [](const ab::Sample& s) { return s.u; });
  arrays["follower_velocity"] =
      columns(run, [](const ab::Sample& s) { return s.follower_velocity; });
  return arrays;
}

// des run without its files: the model, the supervisor, the runs with and without
// smoothing, and the summary.json object with the keys des run adds to the library's.
py::tuple run_scenario(const ab::Scenario& scenario, bool fig3, bool assume_certified) {
  std::optional<ab::FormationModel> model;
  ab::FormationRun run;
  nlohmann::ordered_json summary;
  {
    const LongCall call;
    model.emplace(scenario, model_options(assume_certified));
    ab::FormationRunOptions options;
    options.source = fig3 ? ab::SupervisorSource::fig3 : ab::SupervisorSource::synthesis;
    run = ab::run_formation(*model, options);
    if (run.supervisor_empty()) throw des::ModelError(ab::empty_supervisor_reason());
    summary = ab::to_json(*model, run);
  }
  return py::make_tuple(to_python(summary), trajectory(run.smoothed));
}

// None or one automaton, kept alive while the library runs without the GIL.
AutomatonList optional_automaton(const py::object& automaton, const char* argument) {
  if (automaton.is_none()) return {};
  if (!py::isinstance<Automaton>(automaton))
    throw py::type_error(std::string(argument) + ": expected a des.Automaton");
  return automaton_list(automaton, argument);
}

// The model of des simulate and des verify: built from the scenario, or over a plant
// written before (checked against the scenario, neither rebuilt nor re-certified unless
// `certify_given`, as the verifier needs the certificates).
ab::FormationModel formation_model(const ab::Scenario& scenario, const AutomatonList& plant,
                                   bool assume_certified, bool certify_given) {
  const ab::ModelOptions options = model_options(assume_certified);
  if (plant.pointers.empty()) return ab::FormationModel(scenario, options);
  std::optional<ab::Certification> certification;
  if (certify_given) certification = ab::certify_scenario(scenario, options);
  return ab::FormationModel(scenario, *plant.pointers[0], "plant", std::move(certification));
}

py::tuple simulate_scenario(const ab::Scenario& scenario, const py::object& supervisor,
                            const py::object& plant, bool smoothing, bool assume_certified,
                            std::optional<std::uint64_t> realisation_seed,
                            std::optional<std::uint64_t> noise_seed,
                            std::optional<std::pair<double, double>> relative_start,
                            std::optional<double> duration) {
  const AutomatonList given = optional_automaton(plant, "plant");
  const AutomatonList chosen = optional_automaton(supervisor, "supervisor");
  if (chosen.pointers.empty()) throw py::type_error("simulate: supervisor= is required");
  ab::FlightRequest request;
  request.realisation_seed = realisation_seed;
  request.noise_seed = noise_seed;
  if (relative_start) request.relative_start = ab::Vec2(relative_start->first, relative_start->second);
  request.duration = duration;
  ab::SimulationResult result;
  nlohmann::ordered_json line;
  {
    const LongCall call;
    const ab::FormationModel model = formation_model(scenario, given, assume_certified, false);
    ab::Controller controller(model.plant(), *chosen.pointers[0]);
    ab::SimulationOptions options = ab::simulation_options(scenario);
    options.smoothing = smoothing;
    const ab::Vec2 start = ab::flight_start(request, model, options);
    result = ab::simulate(model, controller, start, options);
    line = ab::simulation_line(model, result);
  }
  return py::make_tuple(to_python(line), trajectory(result));
}

// The checks' options of des.verify's keywords, named as des verify's flags.
ab::VerifyOptions verify_checks(std::size_t samples, std::uint64_t seed, unsigned threads,
                                std::size_t wind_directions, std::size_t air_samples) {
  ab::VerifyOptions checks;
  checks.samples = samples;
  checks.seed = seed;
  checks.threads = threads;
  checks.wind_directions = wind_directions;
  checks.air_samples = air_samples;
  return checks;
}

py::object verify_scenario(const ab::Scenario& scenario, const py::object& supervisor,
                           const py::object& plant, std::size_t samples, std::uint64_t seed,
                           unsigned threads, bool assume_certified, std::size_t wind_directions,
                           std::size_t air_samples) {
  if (!plant.is_none() && supervisor.is_none())
    throw des::InputError("plant", "", "a given plant needs the supervisor made for it (supervisor=)");
  const AutomatonList given = optional_automaton(plant, "plant");
  const AutomatonList chosen = optional_automaton(supervisor, "supervisor");
  nlohmann::ordered_json report;
  {
    const LongCall call;
    const ab::FormationModel model = formation_model(scenario, given, assume_certified, true);
    ab::VerificationOptions options;
    options.assume_certified = assume_certified;
    options.checks = verify_checks(samples, seed, threads, wind_directions, air_samples);
    const des::Automaton used = ab::supervisor_to_verify(
        model, chosen.pointers.empty() ? nullptr : chosen.pointers[0], "supervisor");
    report = ab::to_json(model, ab::verify_formation(model, used, options));
  }
  return to_python(report);
}

py::object campaign_scenario(const ab::Scenario& scenario, std::size_t flights, std::size_t first,
                             std::uint64_t seed, unsigned threads, bool assume_certified) {
  nlohmann::ordered_json report;
  {
    const LongCall call;
    const ab::FormationModel model(scenario, model_options(assume_certified));
    const des::Automaton supervisor = ab::design_supervisor(model).supervisor;
    ab::CampaignOptions options;
    options.flights = flights;
    options.first = first;
    options.seed = seed;
    options.threads = threads;
    report = ab::campaign_report(model, options, ab::run_campaign(model, supervisor, options));
  }
  return to_python(report);
}

py::tuple run_team_scenario(const ab::TeamScenario& team, bool assume_certified,
                            const std::string& synthesis, std::optional<double> duration) {
  nlohmann::ordered_json summary, record;
  {
    const LongCall call;
    ab::TeamRunOptions options;
    options.route = ab::team_route(synthesis, "synthesis");
    options.duration = duration;
    ab::require_nominal_team(team, "flown");
    const ab::TeamModel model(team, model_options(assume_certified));
    const ab::TeamRun run = ab::run_team_formation(model, options);
    if (run.supervisor_empty()) throw des::ModelError(ab::empty_team_supervisor_reason());
    summary = ab::to_json(model, run);
    record = ab::team_record(model, run);
  }
  return py::make_tuple(to_python(summary), to_python(record));
}

py::object verify_team_scenario(const ab::TeamScenario& team, std::size_t samples, std::uint64_t seed,
                                unsigned threads, bool assume_certified, std::size_t wind_directions,
                                std::size_t air_samples, const std::string& synthesis) {
  nlohmann::ordered_json report;
  {
    const LongCall call;
    ab::TeamVerificationOptions options;
    options.route = ab::team_route(synthesis, "synthesis");
    options.assume_certified = assume_certified;
    options.checks = verify_checks(samples, seed, threads, wind_directions, air_samples);
    ab::require_nominal_team(team, "verified");
    const ab::TeamModel model(team, model_options(assume_certified));
    const ab::TeamVerification verification = ab::verify_team_formation(model, options);
    if (verification.supervisor_empty) throw des::ModelError(ab::empty_team_supervisor_reason());
    report = ab::to_json(model, verification);
  }
  return to_python(report);
}

// load(path) and from_dict(d) of a scenario class, by the library's readers of a file
// and of a parsed document.
template <typename Class, typename Value>
void def_readers(Class& cls, Value (*from_file)(const std::string&),
                 Value (*from_document)(const nlohmann::json&, const std::string&), const char* load_doc,
                 const char* dict_doc) {
  cls.def_static(
      "load",
      [from_file](const py::object& path) {
        const std::string file = path_string(path);
        const LongCall call;
        return from_file(file);
      },
      py::arg("path"), load_doc);
  cls.def_static(
      "from_dict",
      [from_document](const py::dict& d) {
        const std::string text = py::module_::import("json").attr("dumps")(d).cast<std::string>();
        return from_document(des::parse_json(text, "<dict>"), "<dict>");
      },
      py::arg("d"), dict_doc);
}

}  // namespace

void bind_formation(py::module_& m) {
  py::tuple labels(ab::kNumLabels);
  for (int i = 0; i < ab::kNumLabels; ++i)
    labels[static_cast<std::size_t>(i)] = std::string(ab::label_name(ab::kLabels[static_cast<std::size_t>(i)]));
  m.attr("LABELS") = labels;

  py::class_<ab::Scenario> scenario(m, "Scenario",
                                    "A leader-follower formation scenario (docs/formats.md), "
                                    "read and validated in full.");
  def_readers(scenario, ab::read_scenario_file, ab::read_scenario, "Reads a scenario file (.json).",
              "A scenario from a dict of the file's form.");
  scenario.def_readonly("name", &ab::Scenario::name)
      .def_property_readonly(
          "region_names",
          [](const ab::Scenario& s) {
            std::vector<std::string> names;
            for (ab::RegionId id = 0; id < s.partition.num_regions(); ++id)
              names.push_back(s.partition.region_name(id));
            return names;
          },
          "The names R_i_j of the partition's regions by id, as run's region column counts "
          "them.")
      .def("__repr__", [](const ab::Scenario& s) {
        return "<des.Scenario " + py::repr(py::str(s.name)).cast<std::string>() + ": " +
               std::to_string(s.partition.num_regions()) + " regions>";
      });

  py::class_<ab::TeamScenario> team(m, "TeamScenario",
                                    "A team of followers around one leader (docs/formats.md, "
                                    "\"Teams\"), read and validated in full.");
  def_readers(team, ab::read_team_scenario_file, ab::read_team_scenario,
              "Reads a team scenario file (.json).", "A team scenario from a dict of the file's form.");
  team.def_readonly("name", &ab::TeamScenario::name)
      .def_property_readonly(
          "followers",
          [](const ab::TeamScenario& team) {
            std::vector<std::string> names;
            for (const ab::TeamMember& member : team.followers) names.push_back(member.name);
            return names;
          },
          "The followers' names, in file order.")
      .def("__repr__", [](const ab::TeamScenario& team) {
        return "<des.TeamScenario " + py::repr(py::str(team.name)).cast<std::string>() + ": " +
               std::to_string(team.followers.size()) + " followers>";
      });

  m.def(
      "certify",
      [](const ab::Scenario& scenario, bool assume_certified) {
        nlohmann::ordered_json report;
        {
          const LongCall call;
          report = ab::certification_report(
              scenario.partition, ab::certify_scenario(scenario, model_options(assume_certified)));
        }
        return to_python(report);
      },
      py::arg("scenario"), py::kw_only(), py::arg("assume_certified") = false,
      "The certification report of des abstract --report, as a dict.");

  m.def(
      "abstract",
      [](const ab::Scenario& scenario, bool assume_certified) {
        std::optional<ab::FormationModel> model;
        nlohmann::ordered_json report;
        {
          const LongCall call;
          model.emplace(scenario, model_options(assume_certified));
          report = ab::certification_report(model->partition(), model->certification());
        }
        return py::make_tuple(model->plant(), to_python(report));
      },
      py::arg("scenario"), py::kw_only(), py::arg("assume_certified") = false,
      "des abstract: the plant automaton (-o) and the certification report (--report).");

  m.def("run", &run_scenario, py::arg("scenario"), py::kw_only(), py::arg("fig3") = false,
        py::arg("assume_certified") = false,
        "des run without its files: the summary.json dict and the smoothed run's "
        "trajectory as a dict of NumPy arrays t, leader, follower, relative, r, theta, "
        "region, label, u, follower_velocity.");

  m.def("campaign", &campaign_scenario, py::arg("scenario"), py::kw_only(),
        py::arg("flights") = 1000, py::arg("first") = 0, py::arg("seed") = 1,
        py::arg("threads") = 1, py::arg("assume_certified") = false,
        "The Monte-Carlo campaign of des_bench_campaign (docs/theory.md, \"Flying in real "
        "air\"): flights [first, first + flights) from keyed admissible starts under the "
        "synthesised supervisor, each with its own gusts and noise; the campaign report "
        "dict (its records, summary distributions and failures).");

  m.def("run", &run_team_scenario, py::arg("scenario"), py::kw_only(),
        py::arg("assume_certified") = false, py::arg("synthesis") = "automatic",
        py::arg("duration") = py::none(),
        "des run on a team (a TeamScenario) without its files: the team's summary.json "
        "dict and its team.json dict; synthesis and duration as --synthesis and "
        "--duration. Raises ModelError when the team's supervisor is empty.");

  m.def("simulate", &simulate_scenario, py::arg("scenario"), py::kw_only(),
        py::arg("supervisor"), py::arg("plant") = py::none(), py::arg("smoothing") = true,
        py::arg("assume_certified") = false, py::arg("realisation_seed") = py::none(),
        py::arg("noise_seed") = py::none(), py::arg("relative_start") = py::none(),
        py::arg("duration") = py::none(),
        "des simulate: the closed loop under a given supervisor (over a plant written "
        "before when plant= is given): the dict of the line it prints (status, samples, "
        "events, switches, max_control_step; in real air detections and chatter) and the "
        "trajectory, as run's. realisation_seed, noise_seed, relative_start (x, y) and "
        "duration as --realisation-seed, --noise-seed, --relative-start and --duration.");

  m.def("verify", &verify_scenario, py::arg("scenario"), py::kw_only(),
        py::arg("supervisor") = py::none(), py::arg("plant") = py::none(),
        py::arg("samples") = 1000, py::arg("seed") = 1, py::arg("threads") = 1,
        py::arg("assume_certified") = false, py::arg("wind_directions") = 8,
        py::arg("air_samples") = 16,
        "des verify --report: the report dict (supervisor: synthesised when None; plant: "
        "one written before, which needs its supervisor; wind_directions and air_samples "
        "as --wind-directions and --air-samples, in real air).");
  m.def("verify", &verify_team_scenario, py::arg("scenario"), py::kw_only(),
        py::arg("samples") = 1000, py::arg("seed") = 1, py::arg("threads") = 1,
        py::arg("assume_certified") = false, py::arg("wind_directions") = 8,
        py::arg("air_samples") = 16, py::arg("synthesis") = "automatic",
        "des verify on a team (a TeamScenario): the report dict, each follower's region "
        "checks and the team's flights; synthesis as --synthesis. Raises ModelError when "
        "the team's supervisor is empty.");
}

}  // namespace des::python
