# A tiny project that uses an installed traction, as a user would.
# Built by tests/cli/install_consumer.sh against a temporary install prefix.
cmake_minimum_required(VERSION 3.22)
project(traction_consumer LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)

# Components the install was built with (bullet, ode), passed by the script so
# that the exported backend targets are checked too.
set(TRACTION_CONSUMER_COMPONENTS "" CACHE STRING "traction components to require")
find_package(traction REQUIRED COMPONENTS ${TRACTION_CONSUMER_COMPONENTS})

add_executable(consumer main.cpp)
target_link_libraries(consumer PRIVATE traction::core)
