#ifndef WALKOPT_STUDY_VIEWER_VIEW_ASSETS_H_
#define WALKOPT_STUDY_VIEWER_VIEW_ASSETS_H_

// The files `study view` inlines into its page, compiled in (study/viewer/embed.cmake).
namespace walkopt {

extern const char* const kViewPageTemplate;  // study/viewer/page.html
extern const char* const kViewScript;        // study/viewer/*.js, in study/CMakeLists.txt's order
extern const char* const kThreeJs;           // libjs-three: three.min.js
extern const char* const kOrbitControlsJs;  // libjs-three's OrbitControls.js (study/CMakeLists.txt)

}  // namespace walkopt

#endif  // WALKOPT_STUDY_VIEWER_VIEW_ASSETS_H_
