// Allocator settings: glibc's heap trimming off for simulation-heavy programs.
#include "core/allocator.h"

#if __has_include(<malloc.h>)
#include <malloc.h>
#endif

namespace samuel::core {

void keepFreedMemory() {
#if defined(__GLIBC__) && defined(M_TRIM_THRESHOLD)
    mallopt(M_TRIM_THRESHOLD, 64 * 1024 * 1024);
#endif
}

}  // namespace samuel::core
