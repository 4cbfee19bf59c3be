// A FlowCheckpoint in an HDF5 group, for the checkpoint files of the coupled and the single-body
// runs (docs/snapshot-schema.md, "Checkpoints and restart"): the group's attributes hold time,
// steps, dt and restart_history, and the names of the arrays in order; each array is a dataset,
// a name "a/b/c" in nested groups.
#pragma once

#include "overtake/io/hdf5.hpp"
#include "overtake/cfd/flow_solver.hpp"

namespace overtake::coupled {

/// Writes `c` into a new subgroup `name` of `parent`.
void write_flow_checkpoint(io::h5::Group& parent, const std::string& name, const cfd::FlowCheckpoint& c);
/// Reads the FlowCheckpoint that write_flow_checkpoint put in `group`.
cfd::FlowCheckpoint read_flow_checkpoint(const io::h5::Group& group);

}  // namespace overtake::coupled
