# The replay viewer's bundle: src/viewer.js and three.js (npm, kernel/viewer/package.json) made into
# one script by esbuild at build time, which `skillforge view` inlines into every page it writes,
# so a page opens offline. `npm ci --prefix kernel/viewer` (scripts/install-deps.sh) fetches them.
set(viewer_dir ${CMAKE_CURRENT_SOURCE_DIR})
set(esbuild ${viewer_dir}/node_modules/.bin/esbuild)
set(bundle ${PROJECT_BINARY_DIR}/${SKILLFORGE_VIEWER_INSTALL_DIR}/viewer.js)
find_program(SKILLFORGE_NODE node)
if(NOT SKILLFORGE_NODE OR NOT EXISTS ${esbuild} OR NOT EXISTS ${viewer_dir}/node_modules/three/package.json)
  message(WARNING "SkillForge: the replay viewer is not built: run scripts/install-deps.sh "
                  "(it needs Node.js and `npm ci --prefix kernel/viewer`); `skillforge view` will say so")
  return()
endif()
add_custom_command(
  OUTPUT ${bundle}
  COMMAND ${esbuild} ${viewer_dir}/src/viewer.js --bundle --format=iife --global-name=SkillForgeViewer
          --minify --target=es2020 --log-level=warning --outfile=${bundle}
  DEPENDS ${viewer_dir}/src/viewer.js ${viewer_dir}/package-lock.json
  WORKING_DIRECTORY ${viewer_dir}
  COMMENT "Bundling the replay viewer with three.js")
add_custom_target(skillforge_viewer ALL DEPENDS ${bundle})
install(FILES ${bundle} DESTINATION ${SKILLFORGE_VIEWER_INSTALL_DIR})
set(SKILLFORGE_HAVE_VIEWER TRUE PARENT_SCOPE)
