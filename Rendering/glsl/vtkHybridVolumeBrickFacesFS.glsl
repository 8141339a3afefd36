//VTK::System::Dec
// Pass 1 of vtkHybridVolumeMapper: first and last hit of the visible bricks in one pass (section
// 3.1), blended with GL_MIN: red keeps the nearest eye depth, green the farthest (negated).

in float eyeDepth;

//VTK::Output::Dec

void main()
{
  gl_FragData[0] = vec4(eyeDepth, -eyeDepth, 0.0, 0.0);
}
