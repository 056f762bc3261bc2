// kanegen runtime: the one CVODE loop: output times, stop times, root events with restarts, recovery
// from repeated solver failures, flag decoding. integrate() is its case without events; the scenario
// simulation (kanegen::simulate) handles contact events through it.
#pragma once

#include <functional>
#include <string>

#include "kanegen/cvode_session.h"

namespace kanegen {

struct EventLoopOptions {
  double t0 = 0, t_end = 1, dt_out = 0.01;  // s; output times t0 + k dt_out, and t_end
  // stop CVODE at every output time (samples are accepted steps) instead of interpolating
  bool stop_at_output_times = false;
  // restarts from the last accepted state after repeated error-test or convergence failures,
  // allowed while each restart is later than the one before
  int max_restarts = 0;
  // the name of state i, for the failure message (which state limits the step); empty: its index
  std::function<std::string(int)> state_name;
};

// what the loop calls; every call returns true to end the integration there
class EventHandler {
 public:
  virtual ~EventHandler() = default;
  // a root of the session's root functions at t: found (nroots) is CVODE's root information
  // (+1 increasing, -1 decreasing, 0 none). The handler may change the state in place; the
  // session is reinitialised after it unless the integration ends.
  virtual bool on_root(double /*t*/, const int* /*found*/) { return false; }
  // an output time t reached (the state is in the session)
  virtual bool on_output(double t) = 0;
  // CVODE failed at t with `flag`: called before the loop throws (e.g. to rethrow a callback's own
  // error, or to say why the right-hand side failed)
  virtual void on_failure(double /*t*/, int /*flag*/) {}
};

struct EventLoopStats {
  long steps = 0, jacobians = 0, newton_iterations = 0, error_test_failures = 0;
  long lin_rhs_evaluations = 0;  // CVODE's difference-quotient Jacobian evaluations of f
  long events = 0, restarts = 0;
  double t_final = 0;
  bool stopped = false;  // a handler ended the integration
};

// integrate the started session `s` (with nroots root functions, 0 for none) from options.t0.
// Throws std::runtime_error "CVODE failed at t = ... (flag f: NAME; k restarts): message".
EventLoopStats run_event_loop(CvodeSession& s, int nroots, const EventLoopOptions& options, EventHandler& handler);

}  // namespace kanegen
