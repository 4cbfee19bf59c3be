// The flow solver's communicator (overtake/cfd/communicator.hpp) on MPI. Its own module (mpi:
// base, cfd and MPI alone), so that a program links MPI without PETSc: Debian's PETSc links the
// OpenMPI build of HDF5, which cannot share a process with the serial HDF5 the product writes with.
#pragma once

#include <mpi.h>

#include <deque>
#include <vector>

#include "overtake/cfd/communicator.hpp"

namespace overtake::mpi {

/// The ranks of an MPI communicator (duplicated, so that the solver's messages never meet the
/// caller's). Sends are buffered (MPI_Isend of a copy, completed later), so a rank never waits
/// on its own send; sums add the ranks' values in rank order on every rank (the same bits
/// everywhere, whatever the MPI library's reduction order).
class MpiCommunicator final : public cfd::Communicator {
 public:
  explicit MpiCommunicator(MPI_Comm communicator);  ///< collective
  ~MpiCommunicator() override;
  MpiCommunicator(const MpiCommunicator&) = delete;
  MpiCommunicator& operator=(const MpiCommunicator&) = delete;
  int rank() const override { return rank_; }
  int size() const override { return size_; }
  void send(int to, int tag, const double* data, std::size_t n) override;
  void receive(int from, int tag, double* data, std::size_t n) override;
  void max(double* values, std::size_t n) override;
  void sum(double* values, std::size_t n) override;
  std::vector<double> gather(const std::vector<double>& mine) override;
  void broadcast(double* values, std::size_t n, int root) override;
  MPI_Comm handle() const { return comm_; }
  /// What this rank has sent its neighbours so far (send), and what it has put into the
  /// collectives (max, sum, gather, broadcast): values and messages or calls.
  long sent_values() const { return sent_values_; }
  long sent_messages() const { return sent_messages_; }
  long collective_values() const { return collective_values_; }
  long collective_calls() const { return collective_calls_; }

 private:
  struct Pending {
    MPI_Request request = MPI_REQUEST_NULL;
    std::vector<double> data;
  };
  void complete_sends(bool wait);
  MPI_Comm comm_ = MPI_COMM_NULL;
  int rank_ = 0, size_ = 1;
  long sent_values_ = 0, sent_messages_ = 0, collective_values_ = 0, collective_calls_ = 0;
  std::deque<Pending> pending_;
};

}  // namespace overtake::mpi
