//VTK::System::Dec
// Pass 1 of vtkHybridVolumeMapper: the faces that bound the visible bricks (proxy geometry for
// the paper's classified slices, section 2: it finds the same first and last hits with a few
// fragments per pixel instead of one per slice).

in vec3 indexPosition;     // a face corner in voxel index space
uniform mat4 indexToClip;   // voxel index space -> clip space
uniform vec4 eyeDepthPlane; // eye depth of index point p: dot(eyeDepthPlane, (p, 1))

out float eyeDepth; // linear in space: keeps its precision at any near and far planes

void main()
{
  eyeDepth = dot(eyeDepthPlane, vec4(indexPosition, 1.0));
  gl_Position = indexToClip * vec4(indexPosition, 1.0);
}
