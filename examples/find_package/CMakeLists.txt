# A project outside stipple's tree that uses the installed core library:
#   cmake -S examples/find_package -B build-example -DCMAKE_PREFIX_PATH=<stipple's install prefix>
cmake_minimum_required(VERSION 3.22)
project(stipple_find_package_example LANGUAGES CXX)

find_package(stipple 0.1 REQUIRED)

add_executable(sample_points main.cpp)
target_compile_features(sample_points PRIVATE cxx_std_20)
target_link_libraries(sample_points PRIVATE stipple::core)
