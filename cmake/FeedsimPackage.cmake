# `make deb` (cd build && cpack -G DEB): build/feedsim_VERSION_ARCH.deb, what `cmake --install`
# installs, under /usr. Its Debian runtime dependencies come from dpkg-shlibdeps (the libraries
# bin/feedsim links: libbullet, liblua5.4, liburdfdom, libassimp, glfw, libpng, ...), plus the
# -dev packages that the installed CMake and pkg-config files find for programs built against it.
set(CPACK_GENERATOR DEB)
set(CPACK_PACKAGE_NAME feedsim)
set(CPACK_PACKAGE_VENDOR "feedsim")
set(CPACK_PACKAGE_DESCRIPTION_SUMMARY "Simulator of a feeding mode for a Kinova JACO2 arm (Bullet, Lua)")
set(CPACK_PACKAGE_CONTACT "feedsim developers <feedsim@localhost>")
set(CPACK_PACKAGING_INSTALL_PREFIX /usr)
set(CPACK_DEBIAN_FILE_NAME DEB-DEFAULT)
set(CPACK_DEBIAN_PACKAGE_SECTION science)
set(CPACK_DEBIAN_PACKAGE_SHLIBDEPS ON)
# for find_package(feedsim) and pkg-config feedsim: the headers and .pc files of what the engine links
set(CPACK_DEBIAN_PACKAGE_RECOMMENDS "libbullet-dev, libeigen3-dev, liburdfdom-dev, libtinyxml-dev, libassimp-dev, liblua5.4-dev, pkg-config")
set(CPACK_STRIP_FILES ON)
include(CPack)
