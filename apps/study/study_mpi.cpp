// The MPI scheduler: rank 0 hands out run indices as ranks become free (dynamic load
// balancing) and writes study.csv; every other rank runs the scene as a child process
// and sends its record back. Without MPI (SLIDEBEAM_WITH_MPI undefined) studies run
// locally only.
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <cstdlib>

#include "apps/study/study_run.h"

#ifdef SLIDEBEAM_WITH_MPI
#include <mpi.h>
#endif

namespace slidebeam::study {

#ifndef SLIDEBEAM_WITH_MPI

bool underMpi() { return false; }
int launcherRank() { return 0; }
int runStudyMpi(PreparedStudy&, const std::atomic<bool>*) { return 1; }

#else

namespace {

constexpr int kWork = 1, kResult = 2, kStop = 3;

double now() { return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count(); }

// Launchers set these for every rank (Open MPI's mpirun, Slurm's srun, MPICH/PMI).
int launcherSize() {
  for (const char* v : {"OMPI_COMM_WORLD_SIZE", "PMI_SIZE", "SLURM_NTASKS", "PMIX_SIZE"})
    if (const char* s = std::getenv(v)) return std::atoi(s);
  return 1;
}

void worker(PreparedStudy& s) {
  for (;;) {
    long i = -1;
    MPI_Status st;
    MPI_Recv(&i, 1, MPI_LONG, 0, MPI_ANY_TAG, MPI_COMM_WORLD, &st);
    if (st.MPI_TAG == kStop) return;
    const double t0 = now();
    const pid_t pid = s.launch(i);
    int status = 0;
    while (waitpid(pid, &status, 0) < 0) {
    }
    const std::string msg = encode(s.collect(i, status, now() - t0));
    MPI_Send(msg.data(), static_cast<int>(msg.size()), MPI_CHAR, 0, kResult, MPI_COMM_WORLD);
  }
}

int coordinator(PreparedStudy& s, int size, const std::atomic<bool>* stop) {
  const auto& pending = s.pending();
  std::size_t next = 0;
  int busy = 0;
  for (int r = 1; r < size; ++r) {  // one run for every worker to start with
    if (next < pending.size()) {
      long i = pending[next++];
      MPI_Send(&i, 1, MPI_LONG, r, kWork, MPI_COMM_WORLD);
      ++busy;
    }
  }
  long done = 0;
  while (busy > 0) {
    // Poll rather than block: a blocking probe spins in Open MPI and would take a core
    // from the workers on an oversubscribed machine.
    MPI_Status st;
    int ready = 0;
    for (;;) {
      MPI_Iprobe(MPI_ANY_SOURCE, kResult, MPI_COMM_WORLD, &ready, &st);
      if (ready) break;
      usleep(2000);
    }
    int n = 0;
    MPI_Get_count(&st, MPI_CHAR, &n);
    std::string msg(static_cast<std::size_t>(n), '\0');
    MPI_Recv(msg.data(), n, MPI_CHAR, st.MPI_SOURCE, kResult, MPI_COMM_WORLD, MPI_STATUS_IGNORE);
    s.record(decode(msg));
    --busy;
    ++done;
    if (!s.options().quiet)
      std::fprintf(stderr, "study: %ld of %zu runs done (%d ranks)\r", done, pending.size(), size);
    if (next < pending.size() && !(stop && stop->load())) {
      long i = pending[next++];
      MPI_Send(&i, 1, MPI_LONG, st.MPI_SOURCE, kWork, MPI_COMM_WORLD);
      ++busy;
    }
  }
  long none = -1;
  for (int r = 1; r < size; ++r) MPI_Send(&none, 1, MPI_LONG, r, kStop, MPI_COMM_WORLD);
  s.flush();
  if (!s.options().quiet)
    std::fprintf(stderr, "%sstudy: %ld runs done on %d ranks\n", isatty(STDERR_FILENO) ? "\n" : "", done, size);
  return (stop && stop->load()) ? 130 : 0;
}

}  // namespace

bool underMpi() { return launcherSize() > 1; }

int launcherRank() {
  if (!underMpi()) return 0;
  for (const char* v : {"OMPI_COMM_WORLD_RANK", "PMI_RANK", "SLURM_PROCID", "PMIX_RANK"})
    if (const char* s = std::getenv(v)) return std::atoi(s);
  return 0;
}

int runStudyMpi(PreparedStudy& s, const std::atomic<bool>* stop) {
  int provided = 0;
  MPI_Init_thread(nullptr, nullptr, MPI_THREAD_SINGLE, &provided);
  int rank = 0, size = 1;
  MPI_Comm_rank(MPI_COMM_WORLD, &rank);
  MPI_Comm_size(MPI_COMM_WORLD, &size);
  int code = 0;
  if (size < 2) {
    std::fprintf(stderr, "study: MPI with one rank; nothing to distribute\n");
    code = 1;
  } else if (rank == 0) {
    code = coordinator(s, size, stop);
  } else {
    worker(s);
  }
  MPI_Finalize();
  return code;
}

#endif

}  // namespace slidebeam::study
