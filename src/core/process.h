#pragma once
// Facts about this process, for benchmarks and training logs.

namespace tandem {

/// Peak resident set size of this process [MiB] (VmHWM of /proc/self/status; 0 where unavailable).
double peak_rss_mib();
/// Current resident set size [MiB] (VmRSS).
double current_rss_mib();

}  // namespace tandem
