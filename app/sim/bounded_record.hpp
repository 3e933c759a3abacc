// A record of per-step or per-frame numbers that stays bounded on a long run: once it holds
// 2 keep values it drops the oldest, keeping the last `keep`, so statistics over it cover the
// last keep to 2 keep entries and appending stays amortised O(1).
#pragma once

#include <cstddef>
#include <vector>

namespace lahaut {

inline void append_bounded(std::vector<double>& record, double value, size_t keep) {
  record.push_back(value);
  if (record.size() >= 2 * keep) record.erase(record.begin(), record.end() - static_cast<long>(keep));
}

}  // namespace lahaut
