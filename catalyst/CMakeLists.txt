# The ParaView Catalyst adaptor (legacy vtkCPProcessor API, Python V2 scripts): optional,
# GSDEM_WITH_CATALYST. Links into the gsdem program, which then accepts --catalyst SCRIPT.py.
# Debian's ParaView Python libraries leave libpython to the program: link it here.
find_package(Python3 REQUIRED COMPONENTS Development)
add_library(gsdem_catalyst catalyst_adaptor.cpp)
target_include_directories(gsdem_catalyst PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
# ...and keep it as a dependency although the adaptor calls no Python function itself
# (Debian links with --as-needed).
target_link_options(gsdem_catalyst PRIVATE "LINKER:--no-as-needed")
target_compile_options(gsdem_catalyst PRIVATE -Wall -Wextra)
target_link_libraries(gsdem_catalyst
  PUBLIC gsdem::io Python3::Python
  PRIVATE ParaView::Catalyst ParaView::PythonCatalyst VTK::PythonInterpreter)

target_link_libraries(gsdem PRIVATE gsdem_catalyst)
install(TARGETS gsdem_catalyst LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR})
target_compile_definitions(gsdem PRIVATE GSDEM_HAVE_CATALYST)
