// Definitions of the shared flags; see common_flags.h.
#include "apps/common_flags.h"

DEFINE_string(out, "",
              "output directory (camera: the camera.csv file); must not exist (written "
              "atomically)");
DEFINE_string(dataset, "", "image-set directory (camera.csv, images.csv, points.csv, "
              "observations.csv, optional eop.csv and truth/)");
DEFINE_uint64(seed, 1, "seed of the random streams (any 64-bit integer)");
DEFINE_int32(run, 0, "run number k >= 0 within the seed's series: stream (seed, k)");
DEFINE_int32(threads, 0, "worker threads; 0 = all cores. Results do not depend on it");
