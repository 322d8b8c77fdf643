// MPI ranks of a campaign (mpi_campaign.hpp): rank 0 hands out items on request, the others send back records.
#include "mpi_campaign.hpp"

#include <mpi.h>

#include <chrono>
#include <cstdlib>
#include <exception>
#include <mutex>
#include <stdexcept>
#include <string>
#include <thread>

namespace rcbf::cli {
namespace {

// Message tags. kRequest (worker -> 0, empty): give me an item. kItem (0 -> worker): "CAMPAIGN RUN CONTROLLER" (the
// campaign's index: 0 alone, the scenario's in a stress suite), or empty when none is left. kRecord (worker -> 0):
// "CAMPAIGN " + a runs.csv line. kDone (worker -> 0, empty): all my threads finished.
constexpr int kRequest = 1, kItem = 2, kRecord = 3, kDone = 4;

void send(const std::string& text, int dest, int tag) {
  MPI_Send(text.data(), static_cast<int>(text.size()), MPI_CHAR, dest, tag, MPI_COMM_WORLD);
}

// Receives the message whose envelope `st` a probe returned.
std::string receive(const MPI_Status& st) {
  int n = 0;
  MPI_Get_count(&st, MPI_CHAR, &n);
  std::string text(static_cast<std::size_t>(n), '\0');
  MPI_Recv(text.data(), n, MPI_CHAR, st.MPI_SOURCE, st.MPI_TAG, MPI_COMM_WORLD, MPI_STATUS_IGNORE);
  return text;
}

bool startedByMpirun() {
  return std::getenv("OMPI_COMM_WORLD_SIZE") != nullptr || std::getenv("PMIX_RANK") != nullptr ||
         std::getenv("PMI_RANK") != nullptr;
}

}  // namespace

MpiJob::MpiJob() {
  if (!startedByMpirun()) return;
  int provided = 0;
  MPI_Init_thread(nullptr, nullptr, MPI_THREAD_SERIALIZED, &provided);
  initialised_ = true;
  if (provided < MPI_THREAD_SERIALIZED)
    throw std::logic_error("MPI: MPI_THREAD_SERIALIZED not provided (got level " + std::to_string(provided) + ")");
  MPI_Comm_rank(MPI_COMM_WORLD, &rank_);
  MPI_Comm_size(MPI_COMM_WORLD, &size_);
}

MpiJob::~MpiJob() {
  if (initialised_ && std::uncaught_exceptions() == 0) MPI_Finalize();
}

walking::CampaignExecutor mpiCoordinator(const MpiJob& job, int jobs,
                                         const std::vector<walking::WorkerFactory>& factories,
                                         std::vector<int>& ran_by_rank) {
  return [&job, jobs, factories, &ran_by_rank](const walking::WorkQueue& queue) {
    ran_by_rank.assign(static_cast<std::size_t>(job.size()), 0);
    std::mutex count_mutex;
    walking::WorkQueue own = queue;  // rank 0's threads: the same queue, counted
    own.deliver = [&](int campaign, const walking::RunRecord& r) {
      const bool more = queue.deliver(campaign, r);
      std::lock_guard<std::mutex> lock(count_mutex);
      ++ran_by_rank[0];
      return more;
    };
    std::exception_ptr local_error;
    std::thread local([&] {
      try {
        walking::runOnThreads(jobs, factories, own);
      } catch (...) {
        local_error = std::current_exception();
      }
    });
    // Polled, not a blocking receive: OpenMPI's blocking calls spin, and this rank's own threads need the core.
    for (int done = 0; done < job.size() - 1;) {
      int flag = 0;
      MPI_Status st;
      MPI_Iprobe(MPI_ANY_SOURCE, MPI_ANY_TAG, MPI_COMM_WORLD, &flag, &st);
      if (!flag) {
        std::this_thread::sleep_for(std::chrono::microseconds(200));
        continue;
      }
      const std::string text = receive(st);
      if (st.MPI_TAG == kRequest) {
        const std::optional<walking::WorkItem> item = queue.next();
        send(item ? std::to_string(item->campaign) + " " + std::to_string(item->draw.index) + " " + walking::toString(item->controller)
                  : std::string(),
             st.MPI_SOURCE, kItem);
      } else if (st.MPI_TAG == kRecord) {
        const std::size_t space = text.find(' ');
        if (space == std::string::npos) throw std::logic_error("MPI: malformed record '" + text + "'");
        queue.deliver(std::stoi(text.substr(0, space)),
                      walking::parseRunLine(text.substr(space + 1), "MPI rank " + std::to_string(st.MPI_SOURCE)));
        std::lock_guard<std::mutex> lock(count_mutex);
        ++ran_by_rank[static_cast<std::size_t>(st.MPI_SOURCE)];
      } else if (st.MPI_TAG == kDone) {
        ++done;
      } else {
        throw std::logic_error("MPI: unexpected message tag " + std::to_string(st.MPI_TAG));
      }
    }
    local.join();
    if (local_error) std::rethrow_exception(local_error);
  };
}

void mpiWorker(const MpiJob& job, int jobs, const std::vector<walking::WorkerFactory>& factories, std::uint64_t seed,
               const std::vector<walking::ExperimentConfig>& configs) {
  if (factories.size() != configs.size())
    throw std::logic_error("mpiWorker: " + std::to_string(factories.size()) + " worker factories for " +
                           std::to_string(configs.size()) + " configs");
  for (const auto& config : configs) config.validate();
  std::mutex mpi;  // MPI_THREAD_SERIALIZED: one thread in MPI at a time
  walking::WorkQueue queue;
  queue.next = [&]() -> std::optional<walking::WorkItem> {
    std::string text;
    {
      std::lock_guard<std::mutex> lock(mpi);
      send(std::string(), 0, kRequest);
      MPI_Status st;
      MPI_Probe(0, kItem, MPI_COMM_WORLD, &st);
      text = receive(st);
    }
    if (text.empty()) return std::nullopt;
    const std::size_t s1 = text.find(' '), s2 = s1 == std::string::npos ? s1 : text.find(' ', s1 + 1);
    if (s2 == std::string::npos) throw std::logic_error("MPI: malformed item '" + text + "'");
    const int campaign = std::stoi(text.substr(0, s1));
    if (campaign < 0 || campaign >= static_cast<int>(configs.size()))
      throw std::logic_error("MPI: item of campaign " + std::to_string(campaign) + " of " +
                             std::to_string(configs.size()));
    walking::WorkItem item;
    item.campaign = campaign;
    item.draw = walking::drawRun(seed, std::stoi(text.substr(s1 + 1, s2 - s1 - 1)),
                                 configs[static_cast<std::size_t>(campaign)]);
    item.controller = walking::controllerKindFromString(text.substr(s2 + 1));
    return item;
  };
  queue.deliver = [&](int campaign, const walking::RunRecord& r) {
    const std::string line = std::to_string(campaign) + " " + walking::formatRunLine(r);
    std::lock_guard<std::mutex> lock(mpi);
    send(line, 0, kRecord);
    return true;
  };
  walking::runOnThreads(jobs, factories, queue);
  send(std::string(), 0, kDone);
}

}  // namespace rcbf::cli
