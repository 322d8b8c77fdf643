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

SimulationResult Simulator::run(double t0, const Eigen::VectorXd& x0, Controller& controller, Observer* observer,
                                const TerminalCheck& terminal) {
  Impl& s = *impl_;
  const SimulationSettings& st = s.settings;
  detail::FlowIntegrator& integ = *s.integrator;
  if (x0.size() != s.n)
    throw std::invalid_argument("Simulator::run: x0 has " + std::to_string(x0.size()) + " entries, expected " +
                                std::to_string(s.n));
  if (!(st.t_final > t0))
    throw std::invalid_argument("SimulationSettings.t_final = " + std::to_string(st.t_final) +
                                ": expected > t0 = " + std::to_string(t0));
  if (!x0.allFinite()) throw std::invalid_argument("Simulator::run: x0 is not finite");

  SimulationResult res;
  integ.restart();
  integ.rhs_evaluations = integ.guard_evaluations = integ.steps = 0;
  s.x = x0;
  double t = t0;
  double t_anchor = t0;  // the sample clock is t_anchor + k T
  long k = 0;
  bool need_sample = true;
  double t_next = t0;

  auto finish = [&](StopReason why, std::string msg, double t_end, const Eigen::VectorXd& x_end) {
    res.reason = why;
    res.message = std::move(msg);
    res.t_end = t_end;
    res.x_end = x_end;
    res.rhs_evaluations = integ.rhs_evaluations;
    res.guard_evaluations = integ.guard_evaluations;
    res.steps = integ.steps;
    return res;
  };

  while (true) {
    if (need_sample) {
      Eigen::VectorXd un = controller.compute(t, s.x);
      if (un.size() != s.m)
        throw std::invalid_argument("Controller returned " + std::to_string(un.size()) + " inputs, expected " +
                                    std::to_string(s.m));
      s.u = un;
      if (observer) observer->onSample(Sample{t, res.samples, res.events, s.x, s.u});
      ++res.samples;
      if (terminal) {
        if (auto why = terminal(t, s.x, s.u)) return finish(StopReason::Terminal, *why, t, s.x);
      }
      ++k;
      t_next = t_anchor + static_cast<double>(k) * st.control_period;
      need_sample = false;
    }
    const double t_stop = std::min(t_next, st.t_final);
    std::string message;
    double t_fail = t;
    switch (integ.advance(t, s.x, t_stop, s.u, s.crossing, message, t_fail)) {
      case detail::Outcome::Failure:
        return finish(StopReason::IntegratorFailure, message + " at t = " + std::to_string(t_fail), t_fail, s.x);
      case detail::Outcome::Reached:
        t = t_stop;
        if (t >= st.t_final) return finish(StopReason::FinalTime, "reached t_final", t, s.x);
        need_sample = true;
        break;
      case detail::Outcome::Event: {
        const detail::Crossing& c = s.crossing;
        res.max_event_bracket = std::max(res.max_event_bracket, c.bracket);
        ResetResult r = s.sys.reset(c.guard, c.t, c.x_minus);
        if (observer) observer->onEvent(Event{c.t, c.guard, res.events, c.x_minus, r});
        if (!r.valid) return finish(StopReason::InvalidReset, r.reason, c.t, c.x_minus);
        if (r.x_plus.size() != s.n || !r.x_plus.allFinite())
          throw std::invalid_argument("HybridSystem::reset returned " + std::to_string(r.x_plus.size()) +
                                      " states (finite: " + (r.x_plus.allFinite() ? "yes" : "no") + "), expected " +
                                      std::to_string(s.n) + " finite states");
        ++res.events;
        s.x = r.x_plus;
        t = c.t;
        if (res.events >= st.max_events)
          return finish(StopReason::MaxEvents, std::to_string(res.events) + " events", t, s.x);
        if (st.sample_at_reset) {
          t_anchor = t;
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
