// kanegen runtime: the CVODE event loop (event_loop.h).
#include "kanegen/event_loop.h"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <stdexcept>
#include <vector>

#include <fmt/format.h>

namespace kanegen {
namespace {

// CVODE's counters restart at every CVodeReInit: add them up before each
void add_counters(CvodeSession& s, EventLoopStats& st) {
  long nst = 0, nje = 0, nni = 0, netf = 0, nfe_ls = 0;
  CVodeGetNumSteps(s.mem(), &nst);
  CVodeGetNumJacEvals(s.mem(), &nje);
  CVodeGetNumNonlinSolvIters(s.mem(), &nni);
  CVodeGetNumErrTestFails(s.mem(), &netf);
  CVodeGetNumLinRhsEvals(s.mem(), &nfe_ls);
  st.steps += nst;
  st.jacobians += nje;
  st.newton_iterations += nni;
  st.error_test_failures += netf;
  st.lin_rhs_evaluations += nfe_ls;
}

// the state whose weighted local error estimate is the largest (the one that limits the step), or
// the first whose estimate is not finite; empty when CVODE has no estimate
std::string limiting_state(CvodeSession& s, const std::function<std::string(int)>& state_name) {
  N_Vector ele = N_VClone(s.vector()), w = N_VClone(s.vector());
  int worst = -1;
  double largest = 0;
  if (ele && w && CVodeGetEstLocalErrors(s.mem(), ele) == CV_SUCCESS && CVodeGetErrWeights(s.mem(), w) == CV_SUCCESS) {
    const double *e = N_VGetArrayPointer(ele), *wt = N_VGetArrayPointer(w);
    for (int i = 0, n = static_cast<int>(N_VGetLength(ele)); i < n && std::isfinite(largest); ++i)
      if (const double x = std::fabs(e[i]) * wt[i]; !(x <= largest)) largest = x, worst = i;
  }
  if (ele) N_VDestroy(ele);
  if (w) N_VDestroy(w);
  if (worst < 0) return "";
  const std::string name = state_name ? state_name(worst) : fmt::format("state {}", worst);
  return std::isfinite(largest) ? fmt::format("the largest local error is in {} ({:.3g} of its tolerance)", name, largest)
                                : fmt::format("the local error of {} is not finite", name);
}

[[noreturn]] void throw_failure(CvodeSession& s, int flag, double t, long restarts,
                                const std::function<std::string(int)>& state_name) {
  char* name = CVodeGetReturnFlagName(flag);  // allocated by SUNDIALS
  const std::string text = name ? name : "?";
  std::free(name);
  std::string msg = fmt::format("CVODE failed at t = {:.9g} (flag {}: {}", t, flag, text);
  if (restarts > 0) msg += fmt::format("; {} restarts", restarts);
  msg += ")";
  if (!s.last_error().empty()) msg += ": " + s.last_error();
  if (flag == CV_TOO_MUCH_WORK || flag == CV_ERR_FAILURE || flag == CV_CONV_FAILURE || flag == CV_TOO_CLOSE) {
    const std::string why = limiting_state(s, state_name);
    if (!why.empty()) msg += "; " + why;
  }
  throw std::runtime_error(msg);
}

}  // namespace

EventLoopStats run_event_loop(CvodeSession& s, int nroots, const EventLoopOptions& o, EventHandler& h) {
  if (!(o.dt_out > 0)) throw std::invalid_argument("event loop: the output interval must be positive");
  if (!(o.t_end >= o.t0)) throw std::invalid_argument("event loop: t_end is before t0");
  EventLoopStats st;
  std::vector<int> found(std::max(nroots, 1), 0);
  double t = o.t0, last_restart_t = -HUGE_VAL;
  bool done = o.t_end <= o.t0;
  for (long k = 1; !done; ++k) {
    const double tout = std::min(o.t0 + k * o.dt_out, o.t_end);
    for (;;) {
      if (o.stop_at_output_times) cvode_check(CVodeSetStopTime(s.mem(), tout), "CVodeSetStopTime");
      const int flag = CVode(s.mem(), tout, s.vector(), &t, CV_NORMAL);
      // repeated error-test or convergence failures: restart from the last accepted state (t, y)
      // with a fresh history and Jacobian, while the restarts make progress
      if ((flag == CV_ERR_FAILURE || flag == CV_CONV_FAILURE) && st.restarts < o.max_restarts && t > last_restart_t) {
        ++st.restarts;
        last_restart_t = t;
        add_counters(s, st);
        cvode_check(CVodeReInit(s.mem(), t, s.vector()), "CVodeReInit");
        continue;
      }
      if (flag < 0) {
        st.t_final = t;
        h.on_failure(t, flag);
        throw_failure(s, flag, t, st.restarts, o.state_name);
      }
      if (flag != CV_ROOT_RETURN) break;
      ++st.events;
      std::fill(found.begin(), found.end(), 0);
      CVodeGetRootInfo(s.mem(), found.data());
      if (h.on_root(t, found.data())) {
        done = st.stopped = true;
        break;
      }
      add_counters(s, st);
      cvode_check(CVodeReInit(s.mem(), t, s.vector()), "CVodeReInit");
      if (tout - t <= 1e-12 * std::max(1.0, std::fabs(t))) break;  // the event is at the output time
    }
    if (done) break;
    if (h.on_output(t)) {
      st.stopped = true;
      break;
    }
    if (tout >= o.t_end) break;
  }
  add_counters(s, st);
  st.t_final = t;
  return st;
}

}  // namespace kanegen
