#include "vtkHybridVolumeImageDisplay.h"

#include "vtkHybridVolumeGL.h"

#include "vtkObjectFactory.h"
#include "vtkOpenGLQuadHelper.h"
#include "vtkOpenGLRenderWindow.h"
#include "vtkOpenGLShaderCache.h"
#include "vtkShaderProgram.h"
#include "vtkTextureObject.h"

#include "vtkHybridVolumeDisplayFS.h"

#include <sstream>

vtkStandardNewMacro(vtkHybridVolumeImageDisplay);

//------------------------------------------------------------------------------
vtkHybridVolumeImageDisplay::vtkHybridVolumeImageDisplay() = default;

//------------------------------------------------------------------------------
vtkHybridVolumeImageDisplay::~vtkHybridVolumeImageDisplay() = default;

//------------------------------------------------------------------------------
std::string vtkHybridVolumeImageDisplay::Display(vtkOpenGLRenderWindow* window, int width,
  int height, const float* rgba, bool scaled, float colorScale, float colorBias)
{
  if (!hvgl::createTexture2D(this->ImageTexture, window,
        scaled ? vtkTextureObject::Linear : vtkTextureObject::Nearest, width, height, 4, VTK_FLOAT,
        rgba))
  {
    std::ostringstream s;
    s << "Cannot display the ray-cast image: OpenGL could not allocate its " << width << " x "
      << height << " RGBA32F texture: render a smaller window";
    return s.str();
  }
  if (!this->Quad)
  {
    this->Quad.reset(new vtkOpenGLQuadHelper(window, nullptr, vtkHybridVolumeDisplayFS, ""));
  }
  else
  {
    window->GetShaderCache()->ReadyShaderProgram(this->Quad->Program);
  }
  if (!this->Quad->Program)
  {
    return "Cannot display the ray-cast image: its shader did not compile";
  }
  // The rays already ended at the opaque geometry: no depth test.
  const hvgl::PremultipliedBlending blending(window->GetState(), false);
  this->ImageTexture->Activate();
  this->Quad->Program->SetUniformi("image", this->ImageTexture->GetTextureUnit());
  this->Quad->Program->SetUniformi("scaled", scaled ? 1 : 0);
  const bool windowLevel = colorScale != 1.0f || colorBias != 0.0f;
  this->Quad->Program->SetUniformi("windowLevel", windowLevel ? 1 : 0);
  this->Quad->Program->SetUniformf("colorScale", colorScale);
  this->Quad->Program->SetUniformf("colorBias", colorBias);
  this->Quad->Render();
  this->ImageTexture->Deactivate();
  return std::string();
}

//------------------------------------------------------------------------------
void vtkHybridVolumeImageDisplay::ReleaseGraphicsResources(vtkWindow* window)
{
  this->ImageTexture->ReleaseGraphicsResources(window);
  this->Quad.reset();
}

//------------------------------------------------------------------------------
void vtkHybridVolumeImageDisplay::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "ImageTexture: " << this->ImageTexture->GetWidth() << " x "
     << this->ImageTexture->GetHeight() << (this->ImageTexture->GetHandle() ? "" : " (released)")
     << "\n";
  os << indent << "Quad: " << (this->Quad ? "made" : "none") << "\n";
}
