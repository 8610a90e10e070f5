#pragma once
// The processes of one run: the MPI world (Debian's OpenMPI, when Strider was built with it)
// or a single process. The GA (strider-optimize) sums its fitness vectors over them; the PPO
// trainer (strider-train) averages its gradients and observation statistics over them.
//
//   strider::ranks::Processes processes(argc, argv);   // MPI_Init, once, in main
//   processes.sum(values);                             // element-wise sum over the ranks, in place
//
// Without MPI (or started without mpirun) there is one rank and sum() leaves values as they are.

#include <span>

namespace strider::ranks {

class Processes {
 public:
  Processes(int& argc, char**& argv);
  ~Processes();
  Processes(const Processes&) = delete;
  Processes& operator=(const Processes&) = delete;

  int rank() const { return rank_; }
  int size() const { return size_; }
  bool lead() const { return rank_ == 0; }

  // Element-wise sum over every rank (MPI_Allreduce); every rank must call it with the same size.
  static void sum(std::span<double> values);
  // Ends every rank with this exit code: one rank failing alone would leave the others waiting
  // in sum(). Does nothing with one rank.
  void abort_all(int code) const;

  // Whether this build has MPI.
  static bool with_mpi();

 private:
  int rank_ = 0;
  int size_ = 1;
};

}  // namespace strider::ranks
