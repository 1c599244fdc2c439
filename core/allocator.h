#pragma once
/// Process-wide allocator settings for simulation-heavy programs.

namespace samuel::core {

/// Keeps the memory one episode frees for the next instead of returning it to the system.
/// Every episode near an obstacle builds a Box2D world (about 200 KB with its allocators) and
/// frees it; glibc hands the top of the main heap back to the kernel once it passes 128 KB, so
/// the next episode faults the same pages in again. On a virtual machine that was 70 % of a
/// one-thread run (`samuel bench`). Call once at start-up, before any thread starts; holds at
/// most 64 MB of freed memory. A no-op where the C library has no such setting.
void keepFreedMemory();

}  // namespace samuel::core
