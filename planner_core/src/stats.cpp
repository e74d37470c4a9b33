#include "offroad/common/stats.hpp"

#include <sys/resource.h>

namespace offroad::common {

double peak_rss_mb() {
    rusage usage{};
    if (getrusage(RUSAGE_SELF, &usage) != 0) return 0.0;
    return static_cast<double>(usage.ru_maxrss) / 1024.0;  // Linux: kilobytes
}

void StageTimes::add(const std::string& stage, double seconds) {
    for (auto& [name, value] : stages_) {
        if (name == stage) {
            value += seconds;
            return;
        }
    }
    stages_.emplace_back(stage, seconds);
}

double StageTimes::get(const std::string& stage) const {
    for (const auto& [name, value] : stages_)
        if (name == stage) return value;
    return 0.0;
}

double StageTimes::total_s() const {
    double sum = 0.0;
    for (const auto& entry : stages_) sum += entry.second;
    return sum;
}

}  // namespace offroad::common
