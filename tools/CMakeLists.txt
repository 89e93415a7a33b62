# Thin mains over library functions.
add_executable(ifd ifd_main.cc)
target_link_libraries(ifd PRIVATE ifd_solver gflags)
