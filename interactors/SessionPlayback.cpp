// SPDX-License-Identifier: BSD-3-Clause
#include "SessionPlayback.h"

#include "SceneRenderer.h"
#include "ViewController.h"
#include "scene/SceneTime.h"
#include "vtkQuatviewTrackballStyle.h"

namespace qv {

std::vector<std::string> applySessionSample(const SessionSample& sample, ViewController& view,
                                            Scene& scene, bool waitForSteps) {
  std::vector<std::string> messages;
  if (sample.dataTime && sceneHasSeries(scene)) {
    messages = showDataTime(scene, *sample.dataTime, waitForSteps).messages;
    for (std::size_t i = 0; i < scene.size(); ++i) {
      if (scene.at(i).series) {
        view.updateObject(i); // a new step is a new polydata: drawn anew
      }
    }
  }
  for (const auto& [id, matrix] : sample.objects) {
    if (const auto i = scene.indexOf(id)) {
      scene.setMatrix(id, matrix);
      view.updateObject(*i);
    }
  }
  if (sample.clip) {
    scene.setSection(*sample.clip);
    view.sceneRenderer().updateSection(scene);
  }
  if (!scene.measurements().empty()) {
    view.sceneRenderer().updateMeasurements(scene);
  }
  view.style()->SetCameraState(sample.camera); // updates the camera and renders
  return messages;
}

Keyframe captureKeyframe(double time, const ViewController& view, const Scene& scene) {
  Keyframe k;
  k.time = time;
  k.camera = view.style()->GetCameraState();
  for (std::size_t i = 0; i < scene.size(); ++i) {
    k.objects[scene.at(i).id] = scene.at(i).matrix;
  }
  if (scene.section() != SectionPlane{}) { // on, or off after it was shown
    k.clip = scene.section();
  }
  if (sceneHasSeries(scene) && scene.dataTime()) {
    k.dataTime = scene.dataTime();
  }
  return k;
}

} // namespace qv
