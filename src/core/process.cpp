#include "core/process.h"

#include <fstream>
#include <string>

namespace tandem {

namespace {
double read_status_kib(const std::string& key) {
  std::ifstream in("/proc/self/status");
  std::string line;
  while (std::getline(in, line))
    if (line.rfind(key, 0) == 0) return std::stod(line.substr(key.size()));
  return 0.0;
}
}  // namespace

double peak_rss_mib() { return read_status_kib("VmHWM:") / 1024.0; }
double current_rss_mib() { return read_status_kib("VmRSS:") / 1024.0; }

}  // namespace tandem
