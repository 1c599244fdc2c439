# samuel_simview: the top-down room view. Paints value snapshots, never simulator objects.
add_library(samuel_simview STATIC
  room_snapshot.cpp
  room_view.cpp
)
target_include_directories(samuel_simview PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/..)
target_link_libraries(samuel_simview PUBLIC samuel_core Qt6::Widgets PRIVATE samuel_warnings)
