# A project of its own that uses the installed SDK (tests/sdk/consumer.sh).
cmake_minimum_required(VERSION 3.22)
project(FormationConsumer LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 20)
find_package(FormationDesigner 0.1 REQUIRED)
add_executable(consumer main.cpp)
target_link_libraries(consumer PRIVATE FormationDesigner::core)
