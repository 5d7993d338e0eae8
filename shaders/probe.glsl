// shaders/probe.glsl — what the probe variants of the object's fragment shaders write instead of
// the colour (`vkshade probe`, engine/rendering/probe_readback.h).
//
// A probe pipeline renders the frame into an RGBA32F target and writes one of the fragment's
// inputs: the camera-relative position, the interpolated normal (not re-normalised, flipped on a
// back face as the shading flips it) or, for Gouraud, one interpolated lighting term. The depth
// test keeps the visible fragment's value, so each pixel holds what shaded it. Alpha is
// kProbeObjectAlpha, which the clear colour and the lamp (alpha 1) never write.
// The values are engine::ProbeOutput (engine/rendering/pipelines.h).
layout(constant_id = 16) const int kProbeOutput = 1;  // engine::kSpecProbeOutput

const int kProbePosition = 1;
const int kProbeNormal = 2;
const int kProbeAmbient = 3;   // Gouraud: the interpolated ambient term (before object colour)
const int kProbeDiffuse = 4;   // Gouraud: the interpolated diffuse term
const int kProbeSpecular = 5;  // Gouraud: the interpolated specular term

const float kProbeObjectAlpha = -1.0;
