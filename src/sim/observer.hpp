// Observers receive output instants and events from the simulation loop (odeint's observer role).
#pragma once

#include "observe/snapshot.hpp"

namespace opendraw {

class Observer {
public:
    virtual ~Observer() = default;
    virtual void on_sample(const Snapshot&) {}          // every time.sample_interval_s, t = 0 included
    virtual void on_profile_time(const Snapshot&) {}    // at each outputs.profiles_at_s
    virtual void on_frame(const Snapshot&) {}           // movie frames, at their exact instants
    virtual void on_snapshot_time(const Snapshot&) {}   // at each outputs.snapshots
    virtual void on_release(double /*t_s*/, double /*phi1_rad*/) {}
    virtual void on_attach(double /*t_s*/) {}
};

}  // namespace opendraw
