# Packaging: a Debian package with the programs, the shipped resources and a desktop entry.
# Build it with:  cmake --build --preset dev --target package   (or: cpack --preset ...)
install(DIRECTORY ${PROJECT_SOURCE_DIR}/resources/profiles ${PROJECT_SOURCE_DIR}/resources/seeds
                  ${PROJECT_SOURCE_DIR}/resources/bench
                  ${PROJECT_SOURCE_DIR}/resources/experiments
                  ${PROJECT_SOURCE_DIR}/resources/policies
                  ${PROJECT_SOURCE_DIR}/resources/reference
        DESTINATION share/samuel-studio)
install(FILES ${PROJECT_SOURCE_DIR}/resources/samuel-studio.desktop DESTINATION share/applications)
install(FILES ${PROJECT_SOURCE_DIR}/resources/icons/samuel-studio.svg
        DESTINATION share/icons/hicolor/scalable/apps)
install(FILES ${PROJECT_SOURCE_DIR}/README.md DESTINATION share/doc/samuel-studio)
install(DIRECTORY ${PROJECT_SOURCE_DIR}/docs/ DESTINATION share/doc/samuel-studio)

set(CPACK_PACKAGE_NAME "samuel-studio")
set(CPACK_PACKAGE_VERSION "${PROJECT_VERSION}")
set(CPACK_PACKAGE_DESCRIPTION_SUMMARY "${PROJECT_DESCRIPTION}")
set(CPACK_PACKAGE_CONTACT "Samuel Studio developers")
set(CPACK_PACKAGE_INSTALL_DIRECTORY "samuel-studio")
set(CPACK_GENERATOR "DEB;TGZ")
set(CPACK_PACKAGING_INSTALL_PREFIX "/usr")
set(CPACK_DEBIAN_FILE_NAME DEB-DEFAULT)
set(CPACK_DEBIAN_PACKAGE_SECTION "science")
set(CPACK_DEBIAN_PACKAGE_SHLIBDEPS ON)  # dependencies read off the linked libraries
set(CPACK_STRIP_FILES ON)
set(CPACK_DEBIAN_PACKAGE_DESCRIPTION
    "Learn robot behaviours with SAMUEL's genetic algorithm.\n Rule sets evolve in a simulation of a Nomad 200 crossing a room of random boxes;\n the champion is deployed to a real robot.")
include(CPack)
