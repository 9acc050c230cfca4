// The narrow interface between a stepper and the physics (boost::odeint's system role):
// state in, derivative out, and whether the state just evaluated has crossed an event.
// A stepper knows nothing of rolls or webs.
#pragma once

#include <Eigen/Core>

namespace opendraw {

class OdeSystem {
public:
    virtual ~OdeSystem() = default;
    virtual void derivative(double t, const Eigen::VectorXd& y, Eigen::VectorXd& dydt) = 0;
    // True if the state passed to the last derivative() call has crossed an event condition
    // (release or attach): the stepper then cuts its step there.
    virtual bool event_pending() const { return false; }
};

}  // namespace opendraw
