# A standalone project that uses an installed PeelAway:
#   cmake -S Examples/Cxx -B build-example -DCMAKE_PREFIX_PATH=<prefix>
cmake_minimum_required(VERSION 3.13)
project(PeelAwayExamples LANGUAGES C CXX)

find_package(PeelAway REQUIRED)
find_package(VTK REQUIRED COMPONENTS CommonCore CommonDataModel)

add_executable(PeelTemplateInfo PeelTemplateInfo.cxx)
target_link_libraries(PeelTemplateInfo PRIVATE PeelAway::Filters VTK::CommonCore VTK::CommonDataModel)
