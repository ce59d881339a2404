# Every dependency is a Debian package (scripts/install_deps.sh installs them).

# Bullet: the double-precision build. In single precision 50 ribbons in the mill ended with
# sphere centres inside the bars (docs/numerics.md, "Other choices"); double had none. The
# pkg-config file carries -DBT_USE_DOUBLE_PRECISION, so every target that links Bullet::Bullet
# sees the same ABI.
find_package(PkgConfig REQUIRED)
pkg_check_modules(BULLET64 REQUIRED IMPORTED_TARGET bullet-float64)
add_library(Bullet::Bullet ALIAS PkgConfig::BULLET64)

find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(OpenCV 4 REQUIRED COMPONENTS core imgproc imgcodecs videoio)
find_package(yaml-cpp REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
find_package(CLI11 REQUIRED)
find_package(Threads REQUIRED)
# GCC's OpenMP (libgomp, part of the compiler): the engine's loops over bonds, contacts and
# bodies run on SolverSpec::threads workers.
find_package(OpenMP REQUIRED COMPONENTS CXX)

function(ribbonmill_warnings target)
  target_compile_options(${target} PRIVATE -Wall -Wextra -Wpedantic -Wshadow)
endfunction()
