# A downstream project that consumes the installed package: find_package(ver) -> ver::ver.
cmake_minimum_required(VERSION 3.25)
project(ver_consumer LANGUAGES CXX)
find_package(ver 0.1 REQUIRED)
add_executable(consumer_shared consumer.cpp)
target_link_libraries(consumer_shared PRIVATE ver::ver)
add_executable(consumer_static consumer.cpp)
target_link_libraries(consumer_static PRIVATE ver::ver_static)
