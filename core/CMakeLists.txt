target_sources(sdmesh PRIVATE
  predicates.cpp
  spatial_index.cpp
  front.cpp
  plane_mesher.cpp
)
