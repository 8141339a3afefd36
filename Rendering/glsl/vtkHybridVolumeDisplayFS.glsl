//VTK::System::Dec
// Hand-back of vtkHybridVolumeMapper: one texel of the ray-cast image per pixel, premultiplied.
// The quad covers the viewport, so texCoord is (pixel + 1/2) / size at pixel centres.

uniform sampler2D image;

in vec2 texCoord;

//VTK::Output::Dec

void main()
{
  gl_FragData[0] = texelFetch(image, ivec2(texCoord * vec2(textureSize(image, 0))), 0);
}
