//VTK::System::Dec
// Hand-back of vtkHybridVolumeMapper: the premultiplied ray-cast image over the viewport. The quad
// covers the viewport, so texCoord is (pixel + 1/2) / size at pixel centres: one texel per pixel
// where the image has the viewport's size, the image stretched with bilinear filtering where it
// does not (ImageSampleDistance). The final colour window / level: rgb * scale + bias * alpha.

uniform sampler2D image;
uniform int scaled;
uniform int windowLevel;
uniform float colorScale;
uniform float colorBias;

in vec2 texCoord;

//VTK::Output::Dec

void main()
{
  vec4 color = scaled != 0 ? texture(image, texCoord)
                           : texelFetch(image, ivec2(texCoord * vec2(textureSize(image, 0))), 0);
  if (windowLevel != 0)
  {
    color.rgb = color.rgb * colorScale + colorBias * color.a;
  }
  gl_FragData[0] = color;
}
