# passid_msgs: the C++ types of idl/*.idl, generated at build time by fastddsgen (never committed).

set(idl_names Common Robot References Telemetry Parameters Events WalkPlan Batches)
set(gen_dir ${CMAKE_CURRENT_BINARY_DIR}/generated/passid_msgs)
file(MAKE_DIRECTORY ${gen_dir})  # fastddsgen needs an existing -d folder
set(gen_sources)
foreach(name ${idl_names})
  set(idl ${CMAKE_CURRENT_SOURCE_DIR}/${name}.idl)
  set(outputs ${gen_dir}/${name}.cxx ${gen_dir}/${name}.h ${gen_dir}/${name}PubSubTypes.cxx
              ${gen_dir}/${name}PubSubTypes.h)
  # -replace: otherwise stale generated files survive a change of the IDL
  add_custom_command(
    OUTPUT ${outputs}
    COMMAND ${FASTDDSGEN} -replace -cs -I ${CMAKE_CURRENT_SOURCE_DIR} -d ${gen_dir} ${idl}
    DEPENDS ${idl} ${CMAKE_CURRENT_SOURCE_DIR}/Common.idl ${CMAKE_CURRENT_SOURCE_DIR}/Robot.idl
            ${CMAKE_CURRENT_SOURCE_DIR}/Telemetry.idl
    COMMENT "fastddsgen ${name}.idl"
    VERBATIM)
  list(APPEND gen_sources ${gen_dir}/${name}.cxx ${gen_dir}/${name}PubSubTypes.cxx)
endforeach()

add_library(passid_msgs STATIC ${gen_sources})
add_library(passid::msgs ALIAS passid_msgs)
target_include_directories(passid_msgs SYSTEM PUBLIC ${CMAKE_CURRENT_BINARY_DIR}/generated)
target_link_libraries(passid_msgs PUBLIC fastrtps fastcdr)
# generated code is not ours to keep warning-free
target_compile_options(passid_msgs PRIVATE -w)
