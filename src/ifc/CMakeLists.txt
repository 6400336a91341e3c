# The IFC reader: the only module that includes IfcPlusPlus; the rest of mortar sees scene types.
mortar_module(ifc
  SOURCES ifc_reader.cpp element_box.cpp step_scan.cpp units.cpp
  DEPENDS mortar::scene)
target_link_libraries(mortar_ifc PRIVATE IfcPlusPlus::IfcPlusPlus)
