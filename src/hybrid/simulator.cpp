// The zero-order-hold / event / reset loop around a FlowIntegrator.
#include "rcbf/hybrid/simulator.hpp"

#include <algorithm>
#include <stdexcept>
#include <string>

#include "flow_integrator.hpp"

namespace rcbf::hybrid {

struct Simulator::Impl {
  HybridSystem& sys;
  SimulationSettings settings;
  int n = 0, m = 0;
  std::unique_ptr<detail::FlowIntegrator> integrator;
  Eigen::VectorXd u, x;
  double t = 0.0;
  detail::Crossing crossing;

  Impl(HybridSystem& s, const SimulationSettings& st) : sys(s), settings(st) {
    settings.validate();
    n = sys.stateSize();
    m = sys.inputSize();
    if (n < 1) throw std::invalid_argument("HybridSystem.stateSize() = " + std::to_string(n) + ": expected >= 1");
    if (m < 0) throw std::invalid_argument("HybridSystem.inputSize() = " + std::to_string(m) + ": expected >= 0");
    if (sys.guardCount() < 0) throw std::invalid_argument("HybridSystem.guardCount(): expected >= 0");
    integrator = settings.method == Method::DormandPrince ? detail::makeDormandPrince(sys, settings)
                                                          : detail::makeCvodeIntegrator(sys, settings);
    u = Eigen::VectorXd::Zero(m);
    x = Eigen::VectorXd::Zero(n);
    crossing.x_minus = Eigen::VectorXd::Zero(n);
  }
};

Simulator::Simulator(HybridSystem& system, const SimulationSettings& settings)
    : impl_(std::make_unique<Impl>(system, settings)) {}

Simulator::~Simulator() = default;

const SimulationSettings& Simulator::settings() const { return impl_->settings; }

void Simulator::start(double t0, const Eigen::VectorXd& x0) {
  Impl& s = *impl_;
  if (x0.size() != s.n)
    throw std::invalid_argument("Simulator: x0 has " + std::to_string(x0.size()) + " entries, expected " +
                                std::to_string(s.n));
  if (!x0.allFinite()) throw std::invalid_argument("Simulator: x0 is not finite");
  s.integrator->restart();
  s.integrator->rhs_evaluations = s.integrator->guard_evaluations = s.integrator->steps = 0;
  s.x = x0;
  s.t = t0;
}

double Simulator::time() const { return impl_->t; }
const Eigen::VectorXd& Simulator::state() const { return impl_->x; }
long Simulator::rhsEvaluations() const { return impl_->integrator->rhs_evaluations; }
long Simulator::guardEvaluations() const { return impl_->integrator->guard_evaluations; }
long Simulator::integratorSteps() const { return impl_->integrator->steps; }

StepResult Simulator::step(const Eigen::VectorXd& u, double t_stop) {
  Impl& s = *impl_;
  if (u.size() != s.m)
    throw std::invalid_argument("Controller returned " + std::to_string(u.size()) + " inputs, expected " +
                                std::to_string(s.m));
  if (!(t_stop > s.t))
    throw std::invalid_argument("Simulator::step: t_stop = " + std::to_string(t_stop) + ", expected > time() = " +
                                std::to_string(s.t));
  StepResult r;
  double t_fail = s.t;
  switch (s.integrator->advance(s.t, s.x, t_stop, u, s.crossing, r.message, t_fail)) {
    case detail::Outcome::Failure:
      r.kind = StepResult::Kind::Failure;
      s.t = r.t = t_fail;
      return r;
    case detail::Outcome::Reached:
      r.kind = StepResult::Kind::Reached;
      s.t = r.t = t_stop;
      return r;
    case detail::Outcome::Event: break;
  }
  const detail::Crossing& c = s.crossing;
  r.t = c.t;
  r.guard = c.guard;
  r.bracket = c.bracket;
  r.x_minus = c.x_minus;
  r.reset = s.sys.reset(c.guard, c.t, c.x_minus);
  s.t = c.t;
  if (!r.reset.valid) {
    r.kind = StepResult::Kind::InvalidReset;
    r.message = r.reset.reason;
    s.x = c.x_minus;
    return r;
  }
  if (r.reset.x_plus.size() != s.n || !r.reset.x_plus.allFinite())
    throw std::invalid_argument("HybridSystem::reset returned " + std::to_string(r.reset.x_plus.size()) +
                                " states (finite: " + (r.reset.x_plus.allFinite() ? "yes" : "no") + "), expected " +
                                std::to_string(s.n) + " finite states");
  r.kind = StepResult::Kind::Event;
  s.x = r.reset.x_plus;
  return r;
}

SimulationResult Simulator::run(double t0, const Eigen::VectorXd& x0, Controller& controller, Observer* observer,
                                const TerminalCheck& terminal) {
  Impl& s = *impl_;
  const SimulationSettings& st = s.settings;
  if (x0.size() != s.n)
    throw std::invalid_argument("Simulator::run: x0 has " + std::to_string(x0.size()) + " entries, expected " +
                                std::to_string(s.n));
  if (!(st.t_final > t0))
    throw std::invalid_argument("SimulationSettings.t_final = " + std::to_string(st.t_final) +
                                ": expected > t0 = " + std::to_string(t0));
  if (!x0.allFinite()) throw std::invalid_argument("Simulator::run: x0 is not finite");

  SimulationResult res;
  start(t0, x0);
  double t_anchor = t0;  // the sample clock is t_anchor + k T
  long k = 0;
  bool need_sample = true;
  double t_next = t0;

  auto finish = [&](StopReason why, std::string msg, double t_end, const Eigen::VectorXd& x_end) {
    res.reason = why;
    res.message = std::move(msg);
    res.t_end = t_end;
    res.x_end = x_end;
    res.rhs_evaluations = s.integrator->rhs_evaluations;
    res.guard_evaluations = s.integrator->guard_evaluations;
    res.steps = s.integrator->steps;
    return res;
  };

  while (true) {
    if (need_sample) {
      Eigen::VectorXd un = controller.compute(s.t, s.x);
      if (un.size() != s.m)
        throw std::invalid_argument("Controller returned " + std::to_string(un.size()) + " inputs, expected " +
                                    std::to_string(s.m));
      s.u = un;
      if (observer) observer->onSample(Sample{s.t, res.samples, res.events, s.x, s.u});
      ++res.samples;
      if (terminal) {
        if (auto why = terminal(s.t, s.x, s.u)) return finish(StopReason::Terminal, *why, s.t, s.x);
      }
      ++k;
      t_next = t_anchor + static_cast<double>(k) * st.control_period;
      need_sample = false;
    }
    const double t_stop = std::min(t_next, st.t_final);
    const StepResult r = step(s.u, t_stop);
    switch (r.kind) {
      case StepResult::Kind::Failure:
        return finish(StopReason::IntegratorFailure, r.message + " at t = " + std::to_string(r.t), r.t, s.x);
      case StepResult::Kind::Reached:
        if (r.t >= st.t_final) return finish(StopReason::FinalTime, "reached t_final", r.t, s.x);
        need_sample = true;
        break;
      case StepResult::Kind::InvalidReset:
      case StepResult::Kind::Event: {
        res.max_event_bracket = std::max(res.max_event_bracket, r.bracket);
        if (observer) observer->onEvent(Event{r.t, r.guard, res.events, r.x_minus, r.reset});
        if (r.kind == StepResult::Kind::InvalidReset) return finish(StopReason::InvalidReset, r.message, r.t, r.x_minus);
        ++res.events;
        if (res.events >= st.max_events)
          return finish(StopReason::MaxEvents, std::to_string(res.events) + " events", r.t, s.x);
        if (st.sample_at_reset) {
          t_anchor = r.t;
          k = 0;
          need_sample = true;
        }
        break;
      }
    }
  }
}

SimulationResult simulate(HybridSystem& system, double t0, const Eigen::VectorXd& x0, Controller& controller,
                          const SimulationSettings& settings, Observer* observer, const TerminalCheck& terminal) {
  Simulator sim(system, settings);
  return sim.run(t0, x0, controller, observer, terminal);
}

}  // namespace rcbf::hybrid
