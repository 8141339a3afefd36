//VTK::System::Dec
// Pass 1 of vtkHybridVolumeMapper: classification and the alpha test (paper section 2.2), and
// first/last hit through min/max blending (section 3.1 in one pass).

uniform sampler3D brickRanges;    // RG: lowest and highest value bin of the (dilated) brick
uniform sampler2D rangeOpacity;   // largest opacity over a bin range, at (lowBin, highBin)
uniform float alphaTestThreshold; // fragments at or below this opacity are discarded

in vec3 brickCoord;

in float eyeDepth;

//VTK::Output::Dec

void main()
{
  ivec2 bins = ivec2(texture(brickRanges, brickCoord).rg * 255.0 + 0.5);
  float opacity = texelFetch(rangeOpacity, bins, 0).r;
  if (opacity <= alphaTestThreshold)
  {
    discard;
  }
  // Blended with GL_MIN: red keeps the nearest eye depth, green the farthest (negated).
  gl_FragData[0] = vec4(eyeDepth, -eyeDepth, 0.0, 0.0);
}
