#include "strider/ranks/ranks.hpp"

#ifdef STRIDER_HAVE_MPI
#include <mpi.h>
#endif

namespace strider::ranks {

#ifdef STRIDER_HAVE_MPI

Processes::Processes(int& argc, char**& argv) {
  MPI_Init(&argc, &argv);
  MPI_Comm_rank(MPI_COMM_WORLD, &rank_);
  MPI_Comm_size(MPI_COMM_WORLD, &size_);
}

Processes::~Processes() { MPI_Finalize(); }

void Processes::sum(std::span<double> values) {
  MPI_Allreduce(MPI_IN_PLACE, values.data(), static_cast<int>(values.size()), MPI_DOUBLE, MPI_SUM, MPI_COMM_WORLD);
}

void Processes::abort_all(int code) const {
  if (size_ > 1) MPI_Abort(MPI_COMM_WORLD, code);
}

bool Processes::with_mpi() { return true; }

#else

Processes::Processes(int&, char**&) {}
Processes::~Processes() = default;
void Processes::sum(std::span<double>) {}
void Processes::abort_all(int) const {}
bool Processes::with_mpi() { return false; }

#endif

}  // namespace strider::ranks
