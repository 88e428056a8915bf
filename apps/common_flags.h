// Flags shared by several subcommands (gflags allows one definition per name). A
// command lists the ones it accepts in Command::common_flags; main.cc rejects the rest.
#ifndef BORESIGHT_APPS_COMMON_FLAGS_H_
#define BORESIGHT_APPS_COMMON_FLAGS_H_

#include <gflags/gflags.h>

DECLARE_string(out);
DECLARE_string(dataset);
DECLARE_uint64(seed);
DECLARE_int32(run);
DECLARE_int32(threads);

#endif  // BORESIGHT_APPS_COMMON_FLAGS_H_
