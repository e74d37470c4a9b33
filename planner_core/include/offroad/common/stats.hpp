#pragma once
// Stage timing and process memory figures reported by the CLI and benchmarks.

#include <chrono>
#include <string>
#include <utility>
#include <vector>

namespace offroad::common {

/// Peak resident set size of this process in MiB (getrusage ru_maxrss).
double peak_rss_mb();

/// Wall-clock stopwatch in seconds.
class Stopwatch {
public:
    Stopwatch() : start_(std::chrono::steady_clock::now()) {}
    double elapsed_s() const {
        return std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
    }
    void restart() { start_ = std::chrono::steady_clock::now(); }

private:
    std::chrono::steady_clock::time_point start_;
};

/// Ordered list of (stage name, seconds); a stage recorded twice accumulates.
class StageTimes {
public:
    void add(const std::string& stage, double seconds);
    double get(const std::string& stage) const;
    double total_s() const;
    const std::vector<std::pair<std::string, double>>& stages() const { return stages_; }

private:
    std::vector<std::pair<std::string, double>> stages_;
};

}  // namespace offroad::common
