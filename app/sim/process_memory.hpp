// Resident memory of this process, from /proc/self/status (Linux), in bytes; 0 if unknown.
#pragma once

#include <cstdint>

namespace lahaut {

uint64_t resident_bytes();       // VmRSS: now
uint64_t peak_resident_bytes();  // VmHWM: the most so far

}  // namespace lahaut
