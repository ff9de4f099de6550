# An outside project built against an installed twinalign (tests/python/test_install.py).
cmake_minimum_required(VERSION 3.20)
project(twinalign_consumer LANGUAGES C)
find_package(twinalign 0.1 REQUIRED)
add_executable(consumer consumer.c)
target_link_libraries(consumer PRIVATE twinalign::twinalign)
