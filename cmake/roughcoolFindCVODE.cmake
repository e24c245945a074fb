# SUNDIALS 6.4 ships a CMake package whose targets reference optional back ends
# (PETSc, hypre, KLU) that Debian splits out, so we locate the two pieces we use directly.
find_path(ROUGHCOOL_CVODE_INCLUDE_DIR cvode/cvode.h)
find_library(ROUGHCOOL_CVODE_LIBRARY sundials_cvode)
find_library(ROUGHCOOL_NVECSERIAL_LIBRARY sundials_nvecserial)
find_library(ROUGHCOOL_SUNMATDENSE_LIBRARY sundials_sunmatrixdense)
find_library(ROUGHCOOL_SUNLINSOLDENSE_LIBRARY sundials_sunlinsoldense)
if(NOT ROUGHCOOL_CVODE_INCLUDE_DIR OR NOT ROUGHCOOL_CVODE_LIBRARY OR NOT ROUGHCOOL_NVECSERIAL_LIBRARY
   OR NOT ROUGHCOOL_SUNMATDENSE_LIBRARY OR NOT ROUGHCOOL_SUNLINSOLDENSE_LIBRARY)
  message(FATAL_ERROR "roughcool needs SUNDIALS CVODE 6.x. On Debian 12 run: sudo cmake/install-deps.sh")
endif()
if(NOT TARGET roughcool_sundials_cvode)
  add_library(roughcool_sundials_cvode INTERFACE IMPORTED)
  target_include_directories(roughcool_sundials_cvode INTERFACE ${ROUGHCOOL_CVODE_INCLUDE_DIR})
  target_link_libraries(roughcool_sundials_cvode INTERFACE ${ROUGHCOOL_CVODE_LIBRARY} ${ROUGHCOOL_NVECSERIAL_LIBRARY}
    ${ROUGHCOOL_SUNLINSOLDENSE_LIBRARY} ${ROUGHCOOL_SUNMATDENSE_LIBRARY})
endif()
