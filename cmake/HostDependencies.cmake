# Host dependencies, all from Debian packages (scripts/install-deps.sh).
find_package(OpenCV 4 REQUIRED COMPONENTS core imgproc imgcodecs videoio)
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(Threads REQUIRED)
if(RIG_BUILD_TESTS)
  find_package(GTest REQUIRED)
  include(GoogleTest)
endif()
if(RIG_BUILD_BENCHMARKS)
  find_package(benchmark REQUIRED)
endif()
include(BulletPrecision)  # defines rig_bullet
