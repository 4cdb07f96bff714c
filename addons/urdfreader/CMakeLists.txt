# Sinew::urdfreader — RBDL's URDF reader on urdfdom (a private dependency).
sinew_add_component(sinew_urdfreader urdfreader src/urdfreader.cc)
target_link_libraries(sinew_urdfreader PUBLIC Sinew::core)
# urdfreader.cc also reads the XML with TinyXML (urdfdom's parser, in urdfdom's link interface).
sinew_link_package(sinew_urdfreader PRIVATE urdfdom::urdfdom_model FIND urdfdom PKG_CONFIG urdfdom tinyxml)

add_executable(rbdl-urdf-inspect tools/rbdl_urdf_inspect.cc)
target_link_libraries(rbdl-urdf-inspect PRIVATE Sinew::urdfreader sinew_cli)
sinew_target_warnings(rbdl-urdf-inspect)
sinew_install_component(sinew_urdfreader urdfreader DESCRIPTION "Sinew URDF reader (RBDL urdfreader add-on)"
  TOOLS rbdl-urdf-inspect)
