// hyperslice under mpirun (docs/DESIGN.md, "Virtual processors on ranks"): the MPI world, and
// `slice` and `timeline` with the complex dealt out to the ranks. Each rank reads from the file only its
// share (cluster/file_rows.h, cluster/share.h) and a share of the blocks whose digests the ranks
// check together; each slice is a collective step: every rank slices its share, and rank 0
// gathers the pieces of their own tetrahedra and merges them into the single process's section
// (the same triangles, vertices and arrays in the same order, so the same files byte for
// byte), which it reports and writes. Only rank 0 prints or writes.
#pragma once

#include <functional>
#include <string>

#include "jobs/slice_job.h"
#include "jobs/timeline_job.h"

namespace hs {

// The ranks of this run: MPI is started when the process was launched by mpirun (OpenMPI's
// OMPI_COMM_WORLD_SIZE, or PMIX_RANK or PMI_SIZE, in its environment) and ended when the
// session goes; otherwise a world of one, and MPI is not touched.
class MpiSession {
 public:
  MpiSession(int& argc, char**& argv);
  ~MpiSession();
  MpiSession(const MpiSession&) = delete;
  MpiSession& operator=(const MpiSession&) = delete;
};
int mpi_rank();  // 0 outside mpirun
int mpi_size();  // 1 outside mpirun

// run_slice_job on every rank of the world (mpi_size() > 1; all ranks call it with the same
// job): the complex dealt out round robin (cluster/deal.h), sliced in parts, the sections
// merged on rank 0, which alone calls on_section and writes the outputs. The file must have
// been validated before (by `hyperslice validate FILE` on one machine: a full validation needs
// the whole complex in one process); its digest is checked over the blocks, a share per rank.
// Refused, on every rank with the same message: --crossings (the self-check needs the whole
// complex), an unvalidated or damaged file, a version 1 file. Throws FileError, ArgumentError.
void run_distributed_slice(const SliceJob& job, const std::function<void(const SectionReport&)>& on_section);

// run_timeline_job on every rank of the world (mpi_size() > 1; all ranks call it with the same
// job): the complex dealt out with the stars of its vertices as the ghost layer, the lower links
// found by the ranks and gathered, the timeline's slices distributed as run_distributed_slice's.
// The report is rank 0's (the others' sections are empty). The file must have been validated
// before, as for a slice. Throws FileError, ArgumentError.
TimelineReport run_distributed_timeline(const TimelineJob& job);

}  // namespace hs
