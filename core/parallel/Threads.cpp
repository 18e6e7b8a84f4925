#include "parallel/Threads.hpp"

#include <atomic>
#include <stdexcept>
#include <string>

#include <omp.h>

namespace numels::parallel {

namespace {
std::atomic<int> count{1};
}  // namespace

void setThreadCount(int n) {
    if (n < 1) throw std::invalid_argument("setThreadCount: " + std::to_string(n) + " threads");
    count = n;
    omp_set_num_threads(n);
}

int threadCount() { return count; }

}  // namespace numels::parallel
