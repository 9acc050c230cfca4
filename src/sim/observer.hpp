// Observers receive output instants and events from the simulation loop (odeint's observer role).
#pragma once

#include "observe/archive.hpp"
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
    // An observer with a position in its outputs (rows written, frames encoded) or a history
    // keeps it in the run's checkpoint: save() when one is written, restore() on --resume.
    virtual void save(ArchiveWriter&) const {}
    virtual void restore(ArchiveReader&) {}
};

}  // namespace opendraw
