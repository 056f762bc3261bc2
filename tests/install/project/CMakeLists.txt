# A user's own project on an installed kanegen: find_package(kanegen) and kanegen_add_model with
# the installed generator; the model's library linked into a program
cmake_minimum_required(VERSION 3.20)
project(kanegen_user LANGUAGES CXX)
find_package(kanegen 0.1 REQUIRED)
kanegen_add_model(double_pendulum MODEL "${KANEGEN_TEST_MODEL}")
add_executable(user main.cpp)
target_link_libraries(user PRIVATE kanegen::model_double_pendulum)
