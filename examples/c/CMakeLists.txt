# The C engine examples built with CMake against an installed umirope
# (scripts/c-install.sh PREFIX):
#
#   cmake -S examples/c -B build -DCMAKE_PREFIX_PATH=PREFIX
#   cmake --build build
#   ./build/c-engine 60
#
# find_package(umirope) gives umirope::umirope (the static library) and
# umirope::umirope_shared; each brings the header's folder.
cmake_minimum_required(VERSION 3.16)
project(umirope_c_examples LANGUAGES C)

find_package(umirope 0.1 REQUIRED CONFIG)

foreach(example engine:main wrap:wrap play:play)
  string(REPLACE ":" ";" parts "${example}")
  list(GET parts 0 name)
  list(GET parts 1 source)
  add_executable(c-${name} ${source}.c)
  target_link_libraries(c-${name} PRIVATE umirope::umirope)
  set_target_properties(c-${name} PROPERTIES C_STANDARD 11 C_STANDARD_REQUIRED ON)
  target_compile_options(c-${name} PRIVATE -Wall -Wextra -Wpedantic -Werror)
endforeach()

# the same engine on the shared library
add_executable(c-engine-shared main.c)
target_link_libraries(c-engine-shared PRIVATE umirope::umirope_shared)
set_target_properties(c-engine-shared PROPERTIES C_STANDARD 11 C_STANDARD_REQUIRED ON)
