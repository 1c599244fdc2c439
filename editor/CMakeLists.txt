# samuel_editor: rule-set models and editing widgets (depends on core, never on simview).
add_library(samuel_editor STATIC
  rule_set_model.cpp
  rule_highlighter.cpp
  rule_text_editor.cpp
  rule_set_document.cpp
  rule_table_model.cpp
  rule_table_delegate.cpp
  rule_table_view.cpp
  interval_editor.cpp
)
target_include_directories(samuel_editor PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/..)
target_link_libraries(samuel_editor PUBLIC samuel_core Qt6::Widgets PRIVATE samuel_warnings)
