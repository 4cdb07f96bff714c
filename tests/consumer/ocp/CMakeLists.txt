# A user project of the optional component Sinew::ocp (shared builds install it): it solves
# the minimum-effort double integrator with both NLP back ends against the install.
# Ipopt and NLopt are private to the component: the consumer never finds them itself.
cmake_minimum_required(VERSION 3.25)
project(sinew_ocp_consumer LANGUAGES CXX)

find_package(Sinew 0.1 CONFIG REQUIRED COMPONENTS ocp)
message(STATUS "ocp consumer: Sinew ${Sinew_VERSION} from ${Sinew_DIR}")

add_executable(sinew-ocp-consumer ocp_consumer.cc)
target_link_libraries(sinew-ocp-consumer PRIVATE Sinew::ocp)
target_compile_options(sinew-ocp-consumer PRIVATE -Wall -Wextra -Wpedantic -Werror)
