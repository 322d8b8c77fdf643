#pragma once
// `mpirun -np K rcbf campaign ...` and `mpirun -np K rcbf stress ...`: the runs spread over K MPI ranks with dynamic
// scheduling (docs/cluster.md, "MPI ranks"). Rank 0 runs the campaign (runs.csv, campaign.json, --resume, progress,
// summary.json: runCampaign, unchanged) or the stress suite (runStress: every scenario's campaign through one joined
// queue, joinQueues) with an executor that runs items on its own --jobs threads and hands the others, one
// (campaign, run, controller) item per request, to ranks 1..K-1; each of those runs them on its own --jobs threads
// and sends back every finished record as its runs.csv line (formatRunLine; parseRunLine inverts it exactly), so
// the records equal those of `--jobs 1`. Without mpirun the program is one rank and MPI is never initialised.
#include "rcbf/walking/batch/campaign.hpp"
#include "rcbf/walking/config/experiment_config.hpp"

#include <cstdint>
#include <vector>

namespace rcbf::cli {

// The MPI job of this process: MPI_Init_thread (MPI_THREAD_SERIALIZED) when started by mpirun (OpenMPI's
// OMPI_COMM_WORLD_SIZE or PMIx's PMIX_RANK in the environment), else one rank without MPI. The destructor calls
// MPI_Finalize, except while an exception unwinds (the rank exits non-zero and mpirun ends the job).
class MpiJob {
 public:
  MpiJob();
  ~MpiJob();
  MpiJob(const MpiJob&) = delete;
  MpiJob& operator=(const MpiJob&) = delete;
  int rank() const { return rank_; }
  int size() const { return size_; }

 private:
  bool initialised_ = false;
  int rank_ = 0;
  int size_ = 1;
};

// Rank 0's executor: `jobs` threads of its own take items from the queue (an item of campaign c runs on a worker of
// factories[c]: one factory for a campaign, one a scenario for a stress suite) while the main thread serves the
// other ranks (requests, records, done); returns when every rank is done. ran_by_rank[r]: the records rank r
// computed (resized to job.size()).
walking::CampaignExecutor mpiCoordinator(const MpiJob& job, int jobs,
                                         const std::vector<walking::WorkerFactory>& factories,
                                         std::vector<int>& ran_by_rank);

// Ranks 1..K-1: `jobs` threads ask rank 0 for items until it has none, run each (of campaign c) on the draw
// drawRun(seed, run, configs[c]) with a worker of factories[c] and send back its record; then tells rank 0 it is
// done. Writes no file. Every rank loads the same configs from the same command line.
void mpiWorker(const MpiJob& job, int jobs, const std::vector<walking::WorkerFactory>& factories, std::uint64_t seed,
               const std::vector<walking::ExperimentConfig>& configs);

}  // namespace rcbf::cli
