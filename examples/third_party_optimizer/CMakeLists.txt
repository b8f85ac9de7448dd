# A third party's optimizer plugin, built against an INSTALLED SkillForge SDK only:
#   cmake -S . -B build -DCMAKE_PREFIX_PATH=<where SkillForge is installed>
#   cmake --build build
# then name build/skillforge_optimizer_one_plus_one.so in a config's `plugins` list
# (or put its folder in SKILLFORGE_PLUGIN_PATH, or `cmake --install build`).
cmake_minimum_required(VERSION 3.25)
project(OnePlusOneOptimizer LANGUAGES CXX)

find_package(SkillForge 0.8 REQUIRED)

skillforge_add_plugin(one_plus_one KIND optimizer SOURCES one_plus_one.cpp)
