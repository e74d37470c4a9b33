# Included from widgets/CMakeLists.txt (the directory of offroad_widgets): compiles
# translations/offroad-planner_*.ts with lrelease and embeds the .qm files under :/i18n with rcc
# (a plain source of the static library; offroad-planner calls Q_INIT_RESOURCE(offroad_translations)).
find_package(Qt6 6.4 REQUIRED COMPONENTS LinguistTools)
file(GLOB OFFROAD_TS_FILES CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/translations/offroad-planner_*.ts)
if(TARGET offroad_widgets AND OFFROAD_TS_FILES)
  qt6_add_lrelease(offroad_widgets TS_FILES ${OFFROAD_TS_FILES} QM_FILES_OUTPUT_VARIABLE OFFROAD_QM_FILES)
  set(_qrc ${CMAKE_CURRENT_BINARY_DIR}/offroad_translations.qrc)
  set(_qrc_text "<RCC><qresource prefix=\"/i18n\">\n")
  foreach(qm ${OFFROAD_QM_FILES})
    get_filename_component(_name ${qm} NAME)
    string(APPEND _qrc_text "<file alias=\"${_name}\">${qm}</file>\n")
  endforeach()
  string(APPEND _qrc_text "</qresource></RCC>\n")
  file(CONFIGURE OUTPUT ${_qrc} CONTENT "${_qrc_text}")
  set(_cpp ${CMAKE_CURRENT_BINARY_DIR}/qrc_offroad_translations.cpp)
  add_custom_command(OUTPUT ${_cpp}
    COMMAND Qt6::rcc --name offroad_translations --output ${_cpp} ${_qrc}
    DEPENDS ${_qrc} ${OFFROAD_QM_FILES}
    COMMENT "Embedding the translations"
    VERBATIM)
  set_source_files_properties(${_cpp} PROPERTIES SKIP_AUTOGEN ON)
  target_sources(offroad_widgets PRIVATE ${_cpp})
endif()
