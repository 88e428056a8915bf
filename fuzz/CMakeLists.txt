# libFuzzer targets, one per reader (see README.md), built only with -DBORESIGHT_FUZZ=ON
# and clang: fuzz_<name> feeds its input to the real reader as one file of a scratch
# copy of tests/data/good. The readers' library gets coverage instrumentation too, or
# libFuzzer would see only the few branches of the driver.
if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  message(FATAL_ERROR "BORESIGHT_FUZZ needs clang: CC=clang CXX=clang++ cmake ...")
endif()
foreach(lib boresight_io ba_model ba_geometry)  # the readers and the time parser
  target_compile_options(${lib} PRIVATE -fsanitize=fuzzer-no-link)
endforeach()

# boresight_add_fuzzer(name reader file): reader 0 ReadImageSet, 1 ReadCalibrationCsv,
# 2 ReadTerrainGrid, 3 ReadOpenCvCamera (the values of BORESIGHT_FUZZ_READER in
# reader_fuzzer.cc).
function(boresight_add_fuzzer name reader file)
  add_executable(fuzz_${name} reader_fuzzer.cc)
  target_compile_definitions(fuzz_${name} PRIVATE
    BORESIGHT_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
    BORESIGHT_FUZZ_READER=${reader} BORESIGHT_FUZZ_FILE="${file}")
  target_compile_options(fuzz_${name} PRIVATE -fsanitize=fuzzer)
  target_link_options(fuzz_${name} PRIVATE -fsanitize=fuzzer)
  target_link_libraries(fuzz_${name} PRIVATE boresight_io)
  set_target_properties(fuzz_${name} PROPERTIES RUNTIME_OUTPUT_DIRECTORY
                        ${PROJECT_BINARY_DIR}/fuzz)
endfunction()

boresight_add_fuzzer(camera 0 camera.csv)
boresight_add_fuzzer(images 0 images.csv)
boresight_add_fuzzer(points 0 points.csv)
boresight_add_fuzzer(observations 0 observations.csv)
boresight_add_fuzzer(eop 0 eop.csv)
boresight_add_fuzzer(truth_cameras 0 truth/cameras.csv)
boresight_add_fuzzer(truth_points 0 truth/points.csv)
boresight_add_fuzzer(truth_images 0 truth/images.csv)
boresight_add_fuzzer(calibration 1 calibration.csv)
boresight_add_fuzzer(terrain 2 terrain.csv)
boresight_add_fuzzer(opencv_yaml 3 opencv.yaml)
boresight_add_fuzzer(opencv_json 3 opencv.json)
