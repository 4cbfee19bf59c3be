#include "overtake/mpi/communicator.hpp"

#include <limits>
#include <stdexcept>
#include <string>

namespace overtake::mpi {

namespace {
void check(int code, const char* call) {
  if (code == MPI_SUCCESS) return;
  char text[MPI_MAX_ERROR_STRING];
  int length = 0;
  MPI_Error_string(code, text, &length);
  throw std::runtime_error(std::string("MPI: ") + call + " failed: " + std::string(text, static_cast<std::size_t>(length)));
}
#define OVERTAKE_MPI_CALL(call) check((call), #call)

int count_of(std::size_t n) {
  if (n > static_cast<std::size_t>(std::numeric_limits<int>::max())) throw std::length_error("an MPI message of more than 2^31 values");
  return static_cast<int>(n);
}
}  // namespace

MpiCommunicator::MpiCommunicator(MPI_Comm communicator) {
  OVERTAKE_MPI_CALL(MPI_Comm_dup(communicator, &comm_));
  MPI_Comm_set_errhandler(comm_, MPI_ERRORS_RETURN);
  MPI_Comm_rank(comm_, &rank_);
  MPI_Comm_size(comm_, &size_);
}

MpiCommunicator::~MpiCommunicator() {
  complete_sends(true);
  MPI_Comm_free(&comm_);
}

void MpiCommunicator::complete_sends(bool wait) {
  while (!pending_.empty()) {
    int done = 0;
    if (wait) {
      MPI_Wait(&pending_.front().request, MPI_STATUS_IGNORE);
      done = 1;
    } else {
      MPI_Test(&pending_.front().request, &done, MPI_STATUS_IGNORE);
    }
    if (!done) return;
    pending_.pop_front();
  }
}

void MpiCommunicator::send(int to, int tag, const double* data, std::size_t n) {
  complete_sends(false);
  sent_values_ += static_cast<long>(n);
  ++sent_messages_;
  Pending& p = pending_.emplace_back();
  p.data.assign(data, data + n);
  OVERTAKE_MPI_CALL(MPI_Isend(p.data.data(), count_of(n), MPI_DOUBLE, to, tag, comm_, &p.request));
}

void MpiCommunicator::receive(int from, int tag, double* data, std::size_t n) {
  MPI_Status status;
  OVERTAKE_MPI_CALL(MPI_Recv(data, count_of(n), MPI_DOUBLE, from, tag, comm_, &status));
  int got = 0;
  MPI_Get_count(&status, MPI_DOUBLE, &got);
  if (got != count_of(n))
    throw std::runtime_error("MPI: rank " + std::to_string(rank_) + " expected " + std::to_string(n) + " values from rank " + std::to_string(from) +
                             " (tag " + std::to_string(tag) + "), got " + std::to_string(got));
}

void MpiCommunicator::max(double* values, std::size_t n) {
  collective_values_ += static_cast<long>(n);
  ++collective_calls_;
  OVERTAKE_MPI_CALL(MPI_Allreduce(MPI_IN_PLACE, values, count_of(n), MPI_DOUBLE, MPI_MAX, comm_));
}

void MpiCommunicator::sum(double* values, std::size_t n) {
  collective_values_ += static_cast<long>(n);
  ++collective_calls_;
  std::vector<double> all(n * static_cast<std::size_t>(size_));
  OVERTAKE_MPI_CALL(MPI_Allgather(values, count_of(n), MPI_DOUBLE, all.data(), count_of(n), MPI_DOUBLE, comm_));
  for (std::size_t k = 0; k < n; ++k) {
    double s = 0.0;
    for (int r = 0; r < size_; ++r) s += all[static_cast<std::size_t>(r) * n + k];
    values[k] = s;
  }
}

std::vector<double> MpiCommunicator::gather(const std::vector<double>& mine) {
  const int n = count_of(mine.size());
  collective_values_ += n;
  ++collective_calls_;
  std::vector<int> counts(static_cast<std::size_t>(size_)), offsets(static_cast<std::size_t>(size_));
  OVERTAKE_MPI_CALL(MPI_Allgather(&n, 1, MPI_INT, counts.data(), 1, MPI_INT, comm_));
  long total = 0;
  for (int r = 0; r < size_; ++r) {
    offsets[static_cast<std::size_t>(r)] = count_of(static_cast<std::size_t>(total));
    total += counts[static_cast<std::size_t>(r)];
  }
  std::vector<double> all(static_cast<std::size_t>(total));
  OVERTAKE_MPI_CALL(MPI_Allgatherv(mine.data(), n, MPI_DOUBLE, all.data(), counts.data(), offsets.data(), MPI_DOUBLE, comm_));
  return all;
}

void MpiCommunicator::broadcast(double* values, std::size_t n, int root) {
  collective_values_ += rank_ == root ? static_cast<long>(n) : 0;
  ++collective_calls_;
  OVERTAKE_MPI_CALL(MPI_Bcast(values, count_of(n), MPI_DOUBLE, root, comm_));
}

}  // namespace overtake::mpi
