# The ParaView Catalyst adaptor (legacy vtkCPProcessor API, Python V2 scripts): optional,
# GSDEM_WITH_CATALYST. A module (libgsdem_catalyst.so) that the gsdem program loads when a run asks
# for Catalyst (--catalyst SCRIPT.py, output.catalyst), so that the other commands start without
# ParaView's libraries (catalyst_module.hpp).
# Debian's ParaView Python libraries leave libpython to the program: link it here.
find_package(Python3 REQUIRED COMPONENTS Development)
add_library(gsdem_catalyst MODULE catalyst_adaptor.cpp)
target_include_directories(gsdem_catalyst PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
# ...and keep it as a dependency although the adaptor calls no Python function itself
# (Debian links with --as-needed).
target_link_options(gsdem_catalyst PRIVATE "LINKER:--no-as-needed")
target_compile_options(gsdem_catalyst PRIVATE -Wall -Wextra)
target_link_libraries(gsdem_catalyst
  PRIVATE gsdem::io Python3::Python ParaView::Catalyst ParaView::PythonCatalyst VTK::PythonInterpreter)

# The program holds the loader only; building it builds the module.
target_sources(gsdem PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/catalyst_module.cpp)
target_include_directories(gsdem PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(gsdem PRIVATE ${CMAKE_DL_LIBS})
add_dependencies(gsdem gsdem_catalyst)
target_compile_definitions(gsdem PRIVATE GSDEM_HAVE_CATALYST)
install(TARGETS gsdem_catalyst LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR})
