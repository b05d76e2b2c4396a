#pragma once
// The viewer's JavaScript (three.js from npm plus viewer/src), bundled into one IIFE at build time
// by viewer/viewer.cmake and embedded as a generated source (viewer_bundle.cpp in the build tree).
#include <string>

namespace tensegrone::viz {

/// The bundle's text, ready to sit inside a <script> element; empty when the build had no npm.
std::string viewerBundle();
/// The three.js version the bundle was made with ("" when there is no bundle).
std::string viewerThreeVersion();

}  // namespace tensegrone::viz
