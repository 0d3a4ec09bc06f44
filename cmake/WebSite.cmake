# cmake -DSOURCE=... -DSITE=... -DCHAPTERS=a,b -P cmake/WebSite.cmake: the static site
# (build-web/site/) around the module the build wrote there: the JS API (web/site/mathsynth-api.js),
# the list of the chapters the module holds (chapters.json), then the pages' part
# (web/assemble-site.sh: the pages, their scripts and style, KaTeX from web/node_modules), so that
# the folder works from any web server's subfolder with no CDN.
file(MAKE_DIRECTORY ${SITE})
file(COPY_FILE ${SOURCE}/web/site/mathsynth-api.js ${SITE}/mathsynth-api.js.tmp)
file(RENAME ${SITE}/mathsynth-api.js.tmp ${SITE}/mathsynth-api.js)
string(REPLACE "," "\", \"" list "${CHAPTERS}")
file(WRITE ${SITE}/chapters.json.tmp "[\"${list}\"]\n")
file(RENAME ${SITE}/chapters.json.tmp ${SITE}/chapters.json)
# An older build's preloaded data: the module's files are embedded in the wasm now (cmake/Web.cmake).
file(REMOVE ${SITE}/mathsynth.data)
if(EXISTS ${SOURCE}/web/assemble-site.sh)
  execute_process(COMMAND bash ${SOURCE}/web/assemble-site.sh ${SITE} RESULT_VARIABLE rc)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "web/assemble-site.sh ${SITE} failed (exit ${rc})")
  endif()
endif()
