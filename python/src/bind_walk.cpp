// rcbf.walking, experiment part: config files, terrain, one run (Walker, walk.hpp), its output files and the
// campaign (campaign.hpp, walk_output.hpp), uncertainty bound files and their estimate (bounds_rabbit.hpp).
// walk(), run_campaign() and estimate_rabbit_bounds() release the GIL: they run C++ only (the campaign on its own
// worker threads), except a WalkOptions.on_control_step callable, which takes the GIL back for each call.
#include "bindings.hpp"
#include "rcbf/core/data_root.hpp"
#include "rcbf/walking/bounds/bounds_estimate.hpp"
#include "rcbf/walking/batch/campaign.hpp"
#include "rcbf/walking/config/experiment_config.hpp"
#include "rcbf/walking/plant/plant_kind.hpp"
#include "rcbf/walking/plant/terrain.hpp"
#include "rcbf/walking/walk/walk.hpp"
#include "rcbf/walking/walk/walk_monitor.hpp"
#include "rcbf/walking/batch/walk_worker.hpp"
#include "rcbf/walking/walk/walk_output.hpp"

#include <pybind11/eigen.h>
#include <pybind11/numpy.h>
#include <pybind11/stl.h>

#include <cstdio>
#include <memory>
#include <stdexcept>
#include <string>

namespace py = pybind11;

namespace rcbf::python {

namespace {

using namespace rcbf::walking;

// CampaignSettings.progress = True: one line on stderr at each tenth of the records (the library prints nothing).
void progressLines(const Progress& p) {
  if (p.kind == Progress::Kind::Message) {
    std::fprintf(stderr, "%s\n", p.message.c_str());
    return;
  }
  if (p.done != p.total && (p.total < 10 || p.done % (p.total / 10) != 0)) return;
  std::fprintf(stderr, "%s%d/%d", p.label.c_str(), p.done, p.total);
  for (const auto& [name, c] : p.live) std::fprintf(stderr, "  %s %d/%d ok", name.c_str(), c.successes, c.runs);
  std::fprintf(stderr, "  %.0f s, ETA %.0f s\n", p.elapsed_s, p.eta_s);
}

// What WalkOptions.on_control_step receives: the const part of the walking controller (last_problem(), result(),
// settings, bounds, dimensions). The controller is only alive during the call, so the view is invalidated when
// the callback returns: a view kept by Python raises RuntimeError instead of reading freed memory, and the
// callback cannot run compute() on (and so change the input of) the controller that is walking.
struct ControllerView {
  const control::Controller* controller = nullptr;
  const control::Controller& get() const {
    if (!controller) throw std::runtime_error("ControllerView: used after its on_control_step call returned");
    return *controller;
  }
};

// A Python callable as WalkOptions.on_control_step. walk() runs without the GIL and copies its options (into the
// result and the feedback), so the copies share one reference through a shared_ptr (no Python reference counting
// without the GIL); the last copy drops the callable with the GIL held, and each call takes the GIL. An exception
// raised by the callable propagates out of walk() unchanged.
struct PyStepHook {
  std::shared_ptr<py::object> fn;

  explicit PyStepHook(py::object f)
      : fn(new py::object(std::move(f)), [](py::object* p) {
          py::gil_scoped_acquire gil;
          delete p;
        }) {}
  void operator()(const control::Controller& c) const {
    py::gil_scoped_acquire gil;
    py::object view = py::cast(ControllerView{&c});
    struct Invalidate {
      ControllerView* v;
      ~Invalidate() { v->controller = nullptr; }
    } invalidate{view.cast<ControllerView*>()};
    (*fn)(view);
  }
};

py::object stepHook(const WalkOptions& o) {
  if (const auto* h = o.on_control_step.target<PyStepHook>()) return *h->fn;
  return py::none();
}

void setStepHook(WalkOptions& o, const py::object& f) {
  if (f.is_none()) {
    o.on_control_step = nullptr;
    return;
  }
  if (!PyCallable_Check(f.ptr()))
    throw py::type_error("on_control_step: expected a callable f(controller) or None, got " +
                         std::string(py::str(py::type::of(f).attr("__name__"))));
  o.on_control_step = PyStepHook(f);
}

// The recorded trajectory as a dict of numpy arrays, one row per control sample: t, step, gait, stance_x,
// x (N x 10), u (N x 4), lambda (N x 2, [F, N]), swing (N x 2), g1, g2, h1, h2, V, fallback.
py::dict trajectoryArrays(const WalkResult& r) {
  const auto n = static_cast<Eigen::Index>(r.trajectory.size());
  Eigen::VectorXd t(n), stance_x(n), V(n), g1(n), g2(n), h1(n), h2(n);
  Eigen::VectorXi step(n), gait(n), fallback(n);
  Eigen::Matrix<double, Eigen::Dynamic, kNx, Eigen::RowMajor> x(n, kNx);
  Eigen::Matrix<double, Eigen::Dynamic, kNu, Eigen::RowMajor> u(n, kNu);
  Eigen::Matrix<double, Eigen::Dynamic, 2, Eigen::RowMajor> lambda(n, 2), swing(n, 2);
  for (Eigen::Index i = 0; i < n; ++i) {
    const WalkSample& s = r.trajectory[i];
    t(i) = s.t;
    step(i) = s.step;
    gait(i) = s.gait;
    stance_x(i) = s.stance_x;
    x.row(i) = s.x.transpose();
    u.row(i) = s.u.transpose();
    lambda.row(i) = s.lambda.transpose();
    swing.row(i) = s.swing.transpose();
    g1(i) = s.footstep.g1;
    g2(i) = s.footstep.g2;
    h1(i) = s.footstep.h1;
    h2(i) = s.footstep.h2;
    V(i) = s.V;
    fallback(i) = s.fallback;
  }
  py::dict d;
  d["t"] = t;
  d["step"] = step;
  d["gait"] = gait;
  d["stance_x"] = stance_x;
  d["x"] = x;
  d["u"] = u;
  d["lambda"] = lambda;
  d["swing"] = swing;
  d["g1"] = g1;
  d["g2"] = g2;
  d["h1"] = h1;
  d["h2"] = h2;
  d["V"] = V;
  d["fallback"] = fallback;
  return d;
}

void bindConfig(py::module_& m) {
  py::class_<TerrainSettings>(m, "TerrainSettings")
      .def(py::init<>())
      .def_readwrite("stones", &TerrainSettings::stones)
      .def_readwrite("step_min", &TerrainSettings::step_min)
      .def_readwrite("step_max", &TerrainSettings::step_max)
      .def_readwrite("width", &TerrainSettings::width);
  py::class_<Stone>(m, "Stone")
      .def_readonly("center", &Stone::center)
      .def_readonly("width", &Stone::width)
      .def("lo", &Stone::lo)
      .def("hi", &Stone::hi)
      .def("contains", &Stone::contains, py::arg("x"));
  py::class_<Terrain>(m, "Terrain", "stones[0] under the start foot at x = 0, stones[1..n] the targets")
      .def_readonly("seed", &Terrain::seed)
      .def_readonly("stones", &Terrain::stones)
      .def("steps", &Terrain::steps)
      .def("mean_step_length", &Terrain::meanStepLength);
  m.def("make_terrain", &makeTerrain, py::arg("settings"), py::arg("seed"));
  m.def("derive_seed", &deriveSeed, py::arg("seed"), py::arg("stream"));

  py::class_<ControllerTuning>(m, "ControllerTuning")
      .def(py::init<>())
      .def_readwrite("eps", &ControllerTuning::eps)
      .def_readwrite("p", &ControllerTuning::p)
      .def_readwrite("p1", &ControllerTuning::p1)
      .def_readwrite("p2", &ControllerTuning::p2)
      .def_readwrite("gamma", &ControllerTuning::gamma)
      .def_readwrite("gamma_b", &ControllerTuning::gamma_b)
      .def_readwrite("reciprocal", &ControllerTuning::reciprocal)
      .def_readwrite("torque_limit", &ControllerTuning::torque_limit)
      .def_readwrite("contact_normal_min", &ControllerTuning::contact_normal_min)
      .def_readwrite("contact_friction", &ControllerTuning::contact_friction)
      .def_readwrite("post_impact_correction", &ControllerTuning::post_impact_correction,
                     "each step's gait starts at the actual post-impact state (start_gait_at)")
      .def_readwrite("project_velocity", &ControllerTuning::project_velocity,
                     "a moving stance foot's velocity projected out of the controller's state (docs/mujoco.md)")
      .def_readwrite("viol_variables", &ControllerTuning::viol_variables,
                     "the QP with the VIOL variables mu_b, mu_c (n = 12) instead of the rows substituted into mu");
  py::class_<FailureCriteria>(m, "FailureCriteria")
      .def(py::init<>())
      .def_readwrite("normal_min", &FailureCriteria::normal_min)
      .def_readwrite("friction", &FailureCriteria::friction)
      .def_readwrite("hip_height_min", &FailureCriteria::hip_height_min)
      .def_readwrite("torso_angle_max", &FailureCriteria::torso_angle_max)
      .def_readwrite("time_limit", &FailureCriteria::time_limit);
  py::class_<GaitChoice>(m, "GaitChoice")
      .def(py::init<>())
      .def_readwrite("files", &GaitChoice::files);
  py::class_<ExperimentConfig>(m, "ExperimentConfig", "config/experiment.yaml (docs/experiment.md)")
      .def(py::init<>())
      .def_readwrite("source", &ExperimentConfig::source)
      .def_readwrite("controller", &ExperimentConfig::controller)
      .def_readwrite("terrain", &ExperimentConfig::terrain)
      .def_readwrite("load_min", &ExperimentConfig::load_min)
      .def_readwrite("load_max", &ExperimentConfig::load_max)
      .def_readwrite("load_position", &ExperimentConfig::load_position)
      .def_readwrite("rotor_inertia", &ExperimentConfig::rotor_inertia)
      .def_readwrite("model", &ExperimentConfig::model)
      .def_readwrite("bounds", &ExperimentConfig::bounds)
      .def_readwrite("gaits", &ExperimentConfig::gaits)
      .def_readwrite("failure", &ExperimentConfig::failure)
      .def_readwrite("control_period", &ExperimentConfig::control_period)
      .def("validate", &ExperimentConfig::validate);
  m.def("load_experiment_config", &loadExperimentConfig, py::arg("path"));
  m.def("parse_experiment_config", &parseExperimentConfig, py::arg("yaml_text"), py::arg("source") = "<string>");
  m.def("config_to_yaml", py::overload_cast<const ExperimentConfig&>(&toYaml), py::arg("config"));
  m.def("config_to_json", py::overload_cast<const ExperimentConfig&>(&toJson), py::arg("config"));
  m.def("resolve_path", &rcbf::resolveDataPath, py::arg("path"), "a data file's path: as given if absolute or present in the current folder, else in the data folder "
        "(rcbf.data_root()); ValueError when in neither");

  py::class_<BoundsFile>(m, "BoundsFile", "config/bounds_15kg.yaml: uncertainty bounds of the robust controllers")
      .def_readwrite("bounds", &BoundsFile::bounds)
      .def_readwrite("raw", &BoundsFile::raw)
      .def_readonly("margin", &BoundsFile::margin)
      .def_readonly("load_max", &BoundsFile::load_max)
      .def_readonly("loads", &BoundsFile::loads)
      .def_readonly("load_position", &BoundsFile::load_position)
      .def_readonly("n_states", &BoundsFile::n_states)
      .def_readonly("method", &BoundsFile::method)
      .def_readonly("version", &BoundsFile::version)
      .def_readonly("qp_kernel", &BoundsFile::qp_kernel);
  m.def("load_bounds_file", &loadBoundsFile, py::arg("path"));
  m.def("bounds_for", &boundsFor, py::arg("file"), py::arg("dims"));
  m.def("bounds_to_yaml", &boundsToYaml, py::arg("file"));

  py::enum_<BoundsMethod>(m, "BoundsMethod")
      .value("Samples", BoundsMethod::Samples)
      .value("Projection", BoundsMethod::Projection);
  py::class_<BoundsSettings>(m, "BoundsSettings", "estimate_rabbit_bounds settings (the options of rcbf bounds)")
      .def(py::init<>())
      .def_readwrite("method", &BoundsSettings::method)
      .def_readwrite("max_delta2", &BoundsSettings::max_delta2)
      .def_readwrite("two_sided", &BoundsSettings::two_sided)
      .def_readwrite("robust_passes", &BoundsSettings::robust_passes)
      .def_readwrite("load_max", &BoundsSettings::load_max)
      .def_readwrite("load_steps", &BoundsSettings::load_steps)
      .def_readwrite("margin", &BoundsSettings::margin)
      .def_readwrite("walks_per_load", &BoundsSettings::walks_per_load)
      .def_readwrite("state_stride", &BoundsSettings::state_stride)
      .def_readwrite("seed", &BoundsSettings::seed)
      .def_readwrite("observed_torque_box", &BoundsSettings::observed_torque_box)
      .def_readwrite("cutoff", &BoundsSettings::cutoff)
      .def("validate", &BoundsSettings::validate);
  m.def("estimate_rabbit_bounds", [](const ExperimentConfig& config, const BoundsSettings& settings) {
        return estimateRabbitBounds(config, settings);
      }, py::arg("config"), py::arg("settings") = BoundsSettings(), py::call_guard<py::gil_scoped_release>(),
      "the bounds file of rcbf bounds: walks of the loaded plants, row bounds fitted to their samples");
}

void bindWalker(py::module_& m) {
  py::enum_<ControllerKind>(m, "ControllerKind")
      .value("Nominal", ControllerKind::Nominal)
      .value("Robust", ControllerKind::Robust)
      .value("Clf", ControllerKind::Clf)
      .value("RobustClf", ControllerKind::RobustClf)
      .value("Adaptive", ControllerKind::Adaptive)
      .def("__str__", [](ControllerKind k) { return std::string(toString(k)); }, py::prepend());
  py::enum_<PlantKind>(m, "PlantKind")
      .value("Rigid", PlantKind::Rigid)
      .value("Mujoco", PlantKind::Mujoco)
      .def("__str__", [](PlantKind k) { return std::string(toString(k)); }, py::prepend());
  m.def("plant_kind_from_string", [](const std::string& name) { return plantKindFromString(name); }, py::arg("name"),
        "'rigid' or 'mujoco'");
  m.def("controller_kind_from_string", &controllerKindFromString, py::arg("name"),
        "'nominal', 'robust', 'clf', 'robust-clf' or 'adaptive'");
  m.def("control_mode", &controlMode, py::arg("kind"), "the QP form of a kind (rcbf.control.Mode)");
  m.def("uses_footstep_barriers", &usesFootstepBarriers, py::arg("kind"));
  m.def("is_robust", &isRobust, py::arg("kind"));
  m.def("controller_settings", &controllerSettings, py::arg("config"), py::arg("kind"), py::arg("n_barriers"));

  py::enum_<FailureReason>(m, "FailureReason")
      .value("None_", FailureReason::None)
      .value("OutsideStone", FailureReason::OutsideStone)
      .value("NormalForce", FailureReason::NormalForce)
      .value("Friction", FailureReason::Friction)
      .value("HipHeight", FailureReason::HipHeight)
      .value("TorsoAngle", FailureReason::TorsoAngle)
      .value("GroundContact", FailureReason::GroundContact)
      .value("InvalidImpact", FailureReason::InvalidImpact)
      .value("TimeLimit", FailureReason::TimeLimit)
      .value("Simulation", FailureReason::Simulation)
      .def("__str__", [](FailureReason r) { return std::string(toString(r)); }, py::prepend());
  py::class_<Failure>(m, "Failure")
      .def_readonly("reason", &Failure::reason)
      .def_readonly("t", &Failure::t)
      .def_readonly("step", &Failure::step)
      .def_readonly("value", &Failure::value)
      .def_readonly("limit", &Failure::limit)
      .def_readonly("margin", &Failure::margin)
      .def_readonly("detail", &Failure::detail);
  py::class_<Landing>(m, "Landing")
      .def_readonly("step", &Landing::step)
      .def_readonly("t", &Landing::t)
      .def_readonly("foot_x", &Landing::foot_x)
      .def_readonly("stone_lo", &Landing::stone_lo)
      .def_readonly("stone_hi", &Landing::stone_hi)
      .def_readonly("step_length", &Landing::step_length)
      .def_readonly("margin", &Landing::margin)
      .def_readonly("inside", &Landing::inside)
      .def_readonly("impact_valid", &Landing::impact_valid);
  py::class_<RunExtremes>(m, "RunExtremes")
      .def_readonly("min_normal_ratio", &RunExtremes::min_normal_ratio)
      .def_readonly("max_friction_ratio", &RunExtremes::max_friction_ratio)
      .def_readonly("max_abs_u", &RunExtremes::max_abs_u)
      .def_readonly("min_h1", &RunExtremes::min_h1)
      .def_readonly("min_h2", &RunExtremes::min_h2)
      .def_readonly("min_g1", &RunExtremes::min_g1)
      .def_readonly("min_g2", &RunExtremes::min_g2)
      .def_readonly("min_hip_height", &RunExtremes::min_hip_height)
      .def_readonly("max_abs_torso", &RunExtremes::max_abs_torso)
      .def_readonly("samples", &RunExtremes::samples);

  py::class_<ControllerView>(m, "ControllerView",
                             "the walking controller as on_control_step sees it (valid during the call only)")
      .def("last_problem", [](const ControllerView& v) { return v.get().lastProblem(); },
           "a copy of the main QP of this step (rcbf.qp.Problem)")
      .def("result", [](const ControllerView& v) { return v.get().result(); }, "a copy of this step's ControlResult")
      .def_property_readonly("settings", [](const ControllerView& v) { return v.get().settings(); })
      .def_property_readonly("bounds", [](const ControllerView& v) { return v.get().bounds(); })
      .def_property_readonly("dimensions", [](const ControllerView& v) { return v.get().dimensions(); })
      .def_property_readonly("valid", [](const ControllerView& v) { return v.controller != nullptr; });

  py::class_<WalkOptions>(m, "WalkOptions")
      .def(py::init([](ControllerKind controller, double load, std::uint64_t seed, bool record,
                       const py::object& on_control_step) {
             WalkOptions o;
             o.controller = controller;
             o.load = load;
             o.seed = seed;
             o.record = record;
             setStepHook(o, on_control_step);
             return o;
           }),
           py::arg("controller") = ControllerKind::Robust, py::arg("load") = 15.0, py::arg("seed") = 3,
           py::arg("record") = false, py::arg("on_control_step") = py::none())
      .def_readwrite("controller", &WalkOptions::controller)
      .def_readwrite("load", &WalkOptions::load)
      .def_readwrite("seed", &WalkOptions::seed)
      .def_readwrite("record", &WalkOptions::record)
      .def_property("on_control_step", &stepHook, &setStepHook,
                    "None or f(view: ControllerView), called after every control step with the GIL held");
  py::class_<WalkResult>(m, "WalkResult")
      .def_readonly("options", &WalkResult::options)
      .def_readonly("terrain", &WalkResult::terrain)
      .def_readonly("success", &WalkResult::success)
      .def_readonly("failure", &WalkResult::failure)
      .def_readonly("landings", &WalkResult::landings)
      .def_readonly("extremes", &WalkResult::extremes)
      .def_readonly("control_steps", &WalkResult::control_steps)
      .def_readonly("qp_fallbacks", &WalkResult::qp_fallbacks)
      .def_readonly("sim_time", &WalkResult::sim_time)
      .def_readonly("wall_time", &WalkResult::wall_time)
      .def_readonly("gait_per_step", &WalkResult::gait_per_step)
      .def_readonly("step_gaits", &WalkResult::step_gaits,
                    "the Gait tracked in each step started (blend, post-impact correction)")
      .def("trajectory", &trajectoryArrays, "recorded samples (WalkOptions.record) as a dict of numpy arrays");

  py::class_<Walker>(m, "Walker", "Runs walks of the stepping-stone experiment (one Walker per thread)")
      .def(py::init<const ExperimentConfig&>(), py::arg("config"))
      .def("walk", &Walker::walk, py::arg("options"), py::call_guard<py::gil_scoped_release>())
      .def("set_bounds", &Walker::setBounds, py::arg("bounds"))
      .def_property_readonly("config", &Walker::config)
      .def_property_readonly("gaits", &Walker::gaits)
      .def_property_readonly("nominal", &Walker::nominal)
      .def("select_gait", &Walker::selectGait, py::arg("distance"));

  m.def("write_trajectory_csv", &writeTrajectoryCsv, py::arg("result"), py::arg("nominal_mass"),
        py::arg("gravity"), py::arg("path"));
  m.def("write_impacts_csv", &writeImpactsCsv, py::arg("result"), py::arg("path"));
  m.def("summary_json", &summaryJson, py::arg("result"), py::arg("config"));
}

void bindCampaign(py::module_& m) {
  py::class_<RunDraw>(m, "RunDraw")
      .def_readonly("index", &RunDraw::index)
      .def_readonly("seed", &RunDraw::seed)
      .def_readonly("load", &RunDraw::load);
  m.def("draw_run", &drawRun, py::arg("campaign_seed"), py::arg("index"), py::arg("config"));
  py::class_<RunRecord>(m, "RunRecord", "one line of runs.csv")
      .def_readonly("run", &RunRecord::run)
      .def_readonly("seed", &RunRecord::seed)
      .def_readonly("load_position", &RunRecord::load_position)
      .def_readonly("link_error_max", &RunRecord::link_error_max)
      .def_readonly("link_hash", &RunRecord::link_hash)
      .def_readonly("plant", &RunRecord::plant)
      .def_readonly("max_slip", &RunRecord::max_slip)
      .def_readonly("max_height_change", &RunRecord::max_height_change)
      .def_property_readonly("contact_timeconst", [](const RunRecord& r) { return r.contact.timeconst; })
      .def_property_readonly("contact_dampratio", [](const RunRecord& r) { return r.contact.dampratio; })
      .def_property_readonly("contact_friction", [](const RunRecord& r) { return r.contact.friction; })
      .def_property_readonly("foot_radius", [](const RunRecord& r) { return r.contact.foot_radius; })
      .def_readonly("torso_bias", &RunRecord::torso_bias)
      .def_readonly("gain_error_max", &RunRecord::gain_error_max)
      .def_readonly("stone_error_x_max", &RunRecord::stone_error_x_max)
      .def_readonly("stone_error_z_max", &RunRecord::stone_error_z_max)
      .def_readonly("max_angle_error", &RunRecord::max_angle_error)
      .def_readonly("max_velocity_error", &RunRecord::max_velocity_error)
      .def_readonly("load", &RunRecord::load)
      .def_readonly("mean_step", &RunRecord::mean_step)
      .def_readonly("controller", &RunRecord::controller)
      .def_readonly("success", &RunRecord::success)
      .def_readonly("reason", &RunRecord::reason)
      .def_readonly("fail_time", &RunRecord::fail_time)
      .def_readonly("fail_step", &RunRecord::fail_step)
      .def_readonly("fail_value", &RunRecord::fail_value)
      .def_readonly("fail_margin", &RunRecord::fail_margin)
      .def_readonly("steps", &RunRecord::steps)
      .def_readonly("min_landing_margin", &RunRecord::min_landing_margin)
      .def_readonly("min_h1", &RunRecord::min_h1)
      .def_readonly("min_h2", &RunRecord::min_h2)
      .def_readonly("min_normal_ratio", &RunRecord::min_normal_ratio)
      .def_readonly("max_friction_ratio", &RunRecord::max_friction_ratio)
      .def_readonly("max_abs_u", &RunRecord::max_abs_u)
      .def_readonly("qp_fallbacks", &RunRecord::qp_fallbacks)
      .def_readonly("sim_time", &RunRecord::sim_time);
  m.def("run_columns", &runColumns);
  m.def("format_run_line", &formatRunLine, py::arg("record"));
  m.def("parse_run_line", &parseRunLine, py::arg("line"), py::arg("source") = "<string>");
  m.def("read_runs", &readRuns, py::arg("path"));
  m.def("to_run_record", &toRunRecord, py::arg("result"), py::arg("draw"));

  py::class_<Shard>(m, "Shard")
      .def(py::init<>())
      .def_readwrite("index", &Shard::index)
      .def_readwrite("count", &Shard::count)
      .def("holds", &Shard::holds, py::arg("run"))
      .def("__repr__", [](const Shard& s) { return "Shard(" + toString(s) + ")"; });
  m.def("parse_shard", &parseShard, py::arg("text"), "\"I/K\" (0-based) -> Shard");
  py::class_<CampaignSettings>(m, "CampaignSettings")
      .def(py::init<>())
      .def_readwrite("runs", &CampaignSettings::runs)
      .def_readwrite("seed", &CampaignSettings::seed)
      .def_readwrite("jobs", &CampaignSettings::jobs)
      .def_readwrite("controllers", &CampaignSettings::controllers)
      .def_readwrite("out_dir", &CampaignSettings::out_dir)
      .def_readwrite("resume", &CampaignSettings::resume)
      .def_readwrite("stop_after", &CampaignSettings::stop_after)
      .def_property(
          "progress", [](const CampaignSettings& s) { return static_cast<bool>(s.on_progress); },
          [](CampaignSettings& s, bool on) { s.on_progress = on ? ProgressCallback(progressLines) : nullptr; },
          "True: a line on stderr at each tenth of the records (the library prints nothing itself)")
      .def_readwrite("shard", &CampaignSettings::shard)
      .def("validate", &CampaignSettings::validate);
  py::class_<ControllerSummary>(m, "ControllerSummary")
      .def_readonly("runs", &ControllerSummary::runs)
      .def_readonly("successes", &ControllerSummary::successes)
      .def_readonly("success_rate", &ControllerSummary::success_rate)
      .def_readonly("failures", &ControllerSummary::failures);
  py::class_<CampaignResult>(m, "CampaignResult")
      .def_readonly("records", &CampaignResult::records)
      .def_readonly("controllers", &CampaignResult::controllers)
      .def_readonly("new_records", &CampaignResult::new_records)
      .def_readonly("complete", &CampaignResult::complete)
      .def_readonly("wall_time", &CampaignResult::wall_time);
  m.def("summarise", &summarise, py::arg("records"));
  m.def("run_campaign", [](const CampaignSettings& s, const ExperimentConfig& c) {
        return runCampaign(s, c, walkWorkers(c, s.controllers));
      }, py::arg("settings"), py::arg("config"), py::call_guard<py::gil_scoped_release>(),
      "the paper's campaign with Walker workers: writes OUT/runs.csv and OUT/summary.json");
  m.def("merge_campaigns", &mergeCampaigns, py::arg("shard_dirs"), py::arg("out_dir"),
        "joins the finished shards of one campaign into out_dir as the unsharded campaign (rcbf campaign merge)");
}

}  // namespace

void bindWalk(py::module_& m) {
  bindConfig(m);
  bindWalker(m);
  bindCampaign(m);
}

}  // namespace rcbf::python
