# Install rules and the Debian package (CPack). Layout under the prefix:
#   bin/rocketsim, bin/rocketsim-cli
#   share/rocketsim/{motors,examples,study,translations}  (found by the programs
#       relative to their own location, designer/formats/data_directories.h)
#   share/doc/rocketsim/                      README and docs/
#   share/applications, share/metainfo, share/mime/packages, share/icons/hicolor
# `cmake --install build --prefix DIR` installs; scripts/package.sh builds and
# checks the .deb.
set(ROCKETSIM_APP_ID "io.github.rocketsim.RocketrySimulator")
set(ROCKETSIM_DATADIR "${CMAKE_INSTALL_DATADIR}/rocketsim")
set(ROCKETSIM_DESKTOP_DIR "${CMAKE_SOURCE_DIR}/resources/desktop")

install(TARGETS rocketsim-cli RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
if(TARGET rocketsim)
  install(TARGETS rocketsim RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
  # The compiled translations (also embedded in the program, which prefers
  # these installed copies).
  foreach(lang de fr)
    install(FILES ${CMAKE_BINARY_DIR}/app/gui/rocketsim_${lang}.qm DESTINATION ${ROCKETSIM_DATADIR}/translations)
  endforeach()
endif()

install(DIRECTORY ${CMAKE_SOURCE_DIR}/resources/motors ${CMAKE_SOURCE_DIR}/resources/examples
  ${CMAKE_SOURCE_DIR}/resources/study DESTINATION ${ROCKETSIM_DATADIR})
install(FILES ${CMAKE_SOURCE_DIR}/README.md DESTINATION ${CMAKE_INSTALL_DOCDIR})
install(DIRECTORY ${CMAKE_SOURCE_DIR}/docs/ DESTINATION ${CMAKE_INSTALL_DOCDIR})

# Desktop integration.
install(FILES ${ROCKETSIM_DESKTOP_DIR}/${ROCKETSIM_APP_ID}.desktop
  DESTINATION ${CMAKE_INSTALL_DATADIR}/applications)
configure_file(${ROCKETSIM_DESKTOP_DIR}/${ROCKETSIM_APP_ID}.metainfo.xml.in
  ${CMAKE_BINARY_DIR}/desktop/${ROCKETSIM_APP_ID}.metainfo.xml @ONLY)
install(FILES ${CMAKE_BINARY_DIR}/desktop/${ROCKETSIM_APP_ID}.metainfo.xml
  DESTINATION ${CMAKE_INSTALL_DATADIR}/metainfo)
install(FILES ${ROCKETSIM_DESKTOP_DIR}/rocketsim-mime.xml DESTINATION ${CMAKE_INSTALL_DATADIR}/mime/packages
  RENAME rocketsim.xml)
install(FILES ${ROCKETSIM_DESKTOP_DIR}/icons/rocketsim.svg
  DESTINATION ${CMAKE_INSTALL_DATADIR}/icons/hicolor/scalable/apps RENAME ${ROCKETSIM_APP_ID}.svg)
file(GLOB ROCKETSIM_ICON_SIZES LIST_DIRECTORIES true RELATIVE ${ROCKETSIM_DESKTOP_DIR}/icons
  ${ROCKETSIM_DESKTOP_DIR}/icons/*x*)
foreach(size ${ROCKETSIM_ICON_SIZES})
  install(FILES ${ROCKETSIM_DESKTOP_DIR}/icons/${size}/rocketsim.png
    DESTINATION ${CMAKE_INSTALL_DATADIR}/icons/hicolor/${size}/apps RENAME ${ROCKETSIM_APP_ID}.png)
endforeach()

# The Debian package: its Depends come from the shared libraries the
# programs link (dpkg-shlibdeps), so Qt, VTK, Open MPI, tinyxml2, zlib ... are
# whatever this build used. The MIME and desktop databases are refreshed by
# the triggers of shared-mime-info and desktop-file-utils.
set(CPACK_PACKAGE_NAME "rocketsim")
set(CPACK_PACKAGE_VENDOR "Rocketry Simulator")
set(CPACK_PACKAGE_DESCRIPTION_SUMMARY "Monte Carlo 6-DOF flight simulator for unguided rockets")
set(CPACK_PACKAGE_DESCRIPTION
  "A six-degrees-of-freedom, stochastic flight simulator for large unguided rockets with a rocket designer, trajectory statistics and 3-D views: the desktop program rocketsim and the command line rocketsim-cli.")
set(CPACK_PACKAGE_VERSION ${PROJECT_VERSION})
set(CPACK_PACKAGE_CONTACT "Rocketry Simulator maintainers <rocketsim@localhost>")
set(CPACK_PACKAGING_INSTALL_PREFIX "/usr")
set(CPACK_STRIP_FILES ON)
set(CPACK_DEBIAN_FILE_NAME DEB-DEFAULT)
set(CPACK_DEBIAN_PACKAGE_SECTION "science")
set(CPACK_DEBIAN_PACKAGE_SHLIBDEPS ON)
# Mesa's drivers are loaded at run time (not linked), and the programs use
# a monospace font for their reports.
set(CPACK_DEBIAN_PACKAGE_RECOMMENDS "libgl1-mesa-dri, fonts-dejavu-core")
set(CPACK_GENERATOR "DEB")
include(CPack)
