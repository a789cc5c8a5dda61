add_library(ooe_sim
  config.cc
  mesh.cc)
add_library(ooe::sim ALIAS ooe_sim)
target_link_libraries(ooe_sim PUBLIC ooe::common PRIVATE assimp::assimp)
