# A project outside slidebeam's tree that uses the installed package, as a user would:
#   cmake -S tests/consumer -B build-consumer -DCMAKE_PREFIX_PATH=<install prefix>
# tools/check_install.sh builds and runs it in CI.
cmake_minimum_required(VERSION 3.20)
project(slidebeam_consumer LANGUAGES CXX)
find_package(slidebeam CONFIG REQUIRED)
add_executable(consumer main.cpp)
target_link_libraries(consumer PRIVATE slidebeam::slidebeam slidebeam::scene)
