cmake_minimum_required(VERSION 3.25)
project(tensegrone_consumer LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 17)
find_package(tensegrone REQUIRED)
add_executable(consumer main.cpp)
target_link_libraries(consumer PRIVATE tensegrone::tensegrone)
# Every installed header in one translation unit (scripts/test-consumer.sh writes it): none may
# reach a header that is not installed.
if(CONSUMER_HEADERS_TU)
  add_library(installed_headers OBJECT ${CONSUMER_HEADERS_TU})
  target_link_libraries(installed_headers PRIVATE tensegrone::tensegrone)
endif()
