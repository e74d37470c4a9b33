#include "offroad/common/memory_budget.hpp"

#include <unistd.h>

#include <cstdio>

#include "offroad/common/error.hpp"

namespace offroad::common {

double default_memory_budget_mb() {
    const long pages = sysconf(_SC_PHYS_PAGES);
    const long page = sysconf(_SC_PAGESIZE);
    if (pages <= 0 || page <= 0) return 4096.0;
    return static_cast<double>(pages) * static_cast<double>(page) / (1024.0 * 1024.0) / 2.0;
}

double planning_memory_mb(std::int64_t width, std::int64_t height) {
    const double cells = static_cast<double>(width) * static_cast<double>(height);
    return kBaseMemoryMb + cells * kPlanningBytesPerCell / (1024.0 * 1024.0);
}

void check_memory_budget(std::int64_t width, std::int64_t height, double cell_m, double budget_mb) {
    const double need = planning_memory_mb(width, height);
    if (need <= budget_mb) return;
    char buf[320];
    std::snprintf(buf, sizeof buf,
                  "the planning grid of %lld x %lld cells of %.2f m needs about %.0f MB, over the "
                  "memory budget of %.0f MB (--max-memory MB; a larger --cell-size needs less)",
                  static_cast<long long>(width), static_cast<long long>(height), cell_m, need,
                  budget_mb);
    throw InputError(buf);
}

}  // namespace offroad::common
