# Host-side helpers shared by the command-line tools and their loaders (numbers, options, JSON,
# bounded file reads, output folders): docs/build.md "Bad input". Host only.
cocarry_host_library(cocarry_hostio SOURCES host_io.cpp)
