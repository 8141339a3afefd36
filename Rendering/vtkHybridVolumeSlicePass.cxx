#include "vtkHybridVolumeSlicePass.h"

#include "vtkHybridVolumeGL.h"
#include "vtkHybridVolumeScene.h"

#include "hvKeptRegion.h"
#include "hvVolume.h"

#include "vtkCamera.h"
#include "vtkObjectFactory.h"
#include "vtkOpenGLRenderWindow.h"
#include "vtkOpenGLShaderCache.h"
#include "vtkOpenGLState.h"
#include "vtkOpenGLVertexArrayObject.h"
#include "vtkPiecewiseFunction.h"
#include "vtkRenderer.h"
#include "vtkShaderProgram.h"
#include "vtkTextureObject.h"
#include "vtkVolume.h"
#include "vtkVolumeProperty.h"
#include "vtk_glew.h"

#include "vtkHybridVolumeKeptRegion.h"
#include "vtkHybridVolumePreviewFS.h"
#include "vtkHybridVolumeSliceHitsFS.h"
#include "vtkHybridVolumeSlicesVS.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <sstream>

vtkStandardNewMacro(vtkHybridVolumeSlicePass);

//------------------------------------------------------------------------------
vtkHybridVolumeSlicePass::vtkHybridVolumeSlicePass() = default;

//------------------------------------------------------------------------------
vtkHybridVolumeSlicePass::~vtkHybridVolumeSlicePass() = default;

//------------------------------------------------------------------------------
void vtkHybridVolumeSlicePass::SetTransferFunctions(
  vtkVolumeProperty* property, vtkPiecewiseFunction* culling, double low, double high)
{
  std::vector<double> rgb(3 * TableSize);
  std::vector<double> opacity(TableSize);
  std::vector<double> cullingOpacity(TableSize);
  hvvtk::sampleColor(property, low, high, TableSize, rgb.data());
  property->GetScalarOpacity(0)->GetTable(low, high, TableSize, opacity.data());
  culling->GetTable(low, high, TableSize, cullingOpacity.data());
  this->Table.assign(8 * TableSize, 0.0f);
  for (int i = 0; i < TableSize; ++i)
  {
    for (int c = 0; c < 3; ++c)
    {
      this->Table[4 * i + c] = static_cast<float>(rgb[3 * i + c]);
    }
    // Opacities clamp to [0, 1], as the optical model and the ray caster's table do.
    this->Table[4 * i + 3] = static_cast<float>(std::min(std::max(opacity[i], 0.0), 1.0));
    this->Table[4 * (TableSize + i)] =
      static_cast<float>(std::min(std::max(cullingOpacity[i], 0.0), 1.0));
  }
  this->TransferUploaded = false;
}

//------------------------------------------------------------------------------
std::string vtkHybridVolumeSlicePass::UploadTextures(
  vtkOpenGLRenderWindow* window, const hvvtk::VolumeData& voxels)
{
  const hv::VolumeView& v = voxels.view;
  const double low = voxels.scalarRange[0];
  const double high = voxels.scalarRange[1];
  if (!this->ScalarsUploaded)
  {
    // 8-bit data as it is; 16-bit data normalized over its range; every other type as float
    // (a converted copy, non-finite voxels replaced). The texture's value t maps back to the
    // scalar offset + scale t.
    double offset = 0.0;
    double scale = 1.0;
    const std::size_t count = static_cast<std::size_t>(v.dims.x) * v.dims.y * v.dims.z;
    std::vector<std::uint16_t> normalized;
    std::vector<float> converted;
    const void* data = v.data;
    int type = VTK_FLOAT;
    if (v.type == hv::ScalarType::UInt8)
    {
      type = VTK_UNSIGNED_CHAR;
      scale = 255.0;
    }
    else if (v.type == hv::ScalarType::Int16 || v.type == hv::ScalarType::UInt16)
    {
      normalized.resize(count);
      const double toUnit = high > low ? 65535.0 / (high - low) : 0.0;
      auto normalize = [&](const auto* values)
      {
        for (std::size_t i = 0; i < count; ++i)
        {
          const double value = static_cast<double>(values[i]);
          normalized[i] = static_cast<std::uint16_t>(std::lround((value - low) * toUnit));
        }
      };
      if (v.type == hv::ScalarType::Int16)
      {
        normalize(static_cast<const std::int16_t*>(v.data));
      }
      else
      {
        normalize(static_cast<const std::uint16_t*>(v.data));
      }
      data = normalized.data();
      type = VTK_UNSIGNED_SHORT;
      offset = low;
      scale = high - low;
    }
    else if (v.type != hv::ScalarType::Float32 || voxels.nonFiniteCount > 0)
    {
      // As float, as the ray caster reads them. A texture must not hold NaN or infinities
      // (filtering spreads them): non-finite voxels go far below the range, where the slice
      // shaders discard them.
      const float below = static_cast<float>(low - 2.0 * (high - low) - 1.0);
      converted.resize(count);
      hv::dispatchField(v,
        [&](const auto& field)
        {
          const glm::ivec3 d = field.dims();
          std::size_t i = 0;
          for (int z = 0; z < d.z; ++z)
          {
            for (int y = 0; y < d.y; ++y)
            {
              for (int x = 0; x < d.x; ++x, ++i)
              {
                const float value = field.value(x, y, z);
                converted[i] = std::isfinite(value) ? value : below;
              }
            }
          }
          return 0;
        });
      data = converted.data();
    }
    if (!hvgl::createTexture3D(this->ScalarTexture, window, vtkTextureObject::Linear, v.dims.x,
          v.dims.y, v.dims.z, 1, type, data))
    {
      std::ostringstream s;
      s << "Cannot render the scalar slices: could not create the " << v.dims.x << " x " << v.dims.y
        << " x " << v.dims.z << " scalar texture";
      return s.str();
    }
    // Table coordinate of the texel holding scalar s: (1/2 + (n - 1) (s - low) / (high - low)) / n.
    const double n = TableSize;
    const double perScalar = high > low ? (n - 1.0) / (high - low) / n : 0.0;
    this->ScalarToTable[0] = static_cast<float>(0.5 / n + (offset - low) * perScalar);
    this->ScalarToTable[1] = static_cast<float>(scale * perScalar);
    this->ScalarsUploaded = true;
  }
  if (!this->TransferUploaded)
  {
    if (!hvgl::createTexture2D(this->TransferTexture, window, vtkTextureObject::Linear, TableSize,
          2, 4, VTK_FLOAT, this->Table.data()))
    {
      return "Cannot render the scalar slices: could not create their transfer-function texture";
    }
    this->TransferUploaded = true;
  }
  return std::string();
}

//------------------------------------------------------------------------------
double vtkHybridVolumeSlicePass::GetSliceSpacing(int axis, const double viewIndex[3]) const
{
  const glm::dvec3 view(viewIndex[0], viewIndex[1], viewIndex[2]);
  // Slices every voxel plane (the plain stack), or closer so that their distance along the view
  // direction stays below the bound (section 2.1): spacing along the axis = bound * cos.
  const double cosine = std::abs(view[axis]) / std::max(glm::length(view), 1e-300);
  return this->ViewIndependentSampling ? std::min(1.0, this->SampleBound * cosine) : 1.0;
}

//------------------------------------------------------------------------------
void vtkHybridVolumeSlicePass::SetKeptRegion(const hv::IndexKeptRegion& region, double hitMargin)
{
  const std::vector<glm::dvec4>& planes = region.planes();
  this->ClippingPlaneCount = static_cast<int>(std::min<std::size_t>(planes.size(), 16));
  for (int i = 0; i < this->ClippingPlaneCount; ++i)
  {
    for (int c = 0; c < 4; ++c)
    {
      this->ClippingPlanes[i][c] = static_cast<float>(planes[i][c]);
    }
  }
  this->Cropping = region.cropping() ? 1 : 0;
  for (int a = 0; a < 3; ++a)
  {
    for (int c = 0; c < 4; ++c)
    {
      this->CroppingAxes[a][c] = static_cast<float>(region.croppingAxis(a)[c]);
    }
    this->CroppingLow[a] = static_cast<float>(region.low(a));
    this->CroppingHigh[a] = static_cast<float>(region.high(a));
  }
  this->CroppingFlags = static_cast<int>(region.croppingFlags());
  this->HitMargin = static_cast<float>(hitMargin);
}

//------------------------------------------------------------------------------
std::string vtkHybridVolumeSlicePass::DrawHits(vtkOpenGLRenderWindow* window, vtkRenderer* ren,
  vtkVolume* vol, const hvvtk::VolumeData& voxels, int axis, const double viewIndex[3])
{
  return this->DrawSlices(window, ren, vol, voxels, false, axis, viewIndex);
}

//------------------------------------------------------------------------------
std::string vtkHybridVolumeSlicePass::RenderPreview(vtkOpenGLRenderWindow* window, vtkRenderer* ren,
  vtkVolume* vol, const hvvtk::VolumeData& voxels, int axis, const double viewIndex[3])
{
  std::string problem = this->UploadTextures(window, voxels);
  if (!problem.empty())
  {
    return problem;
  }
  vtkOpenGLState* state = window->GetState();
  // Opaque geometry drawn before hides the slices behind it; the slices write no depth.
  const hvgl::PremultipliedBlending blending(state, true);
  vtkOpenGLState::ScopedglEnableDisable cullFace(state, GL_CULL_FACE);
  state->vtkglDisable(GL_CULL_FACE);
  problem = this->DrawSlices(window, ren, vol, voxels, true, axis, viewIndex);
  glFinish();
  return problem;
}

//------------------------------------------------------------------------------
std::string vtkHybridVolumeSlicePass::DrawSlices(vtkOpenGLRenderWindow* window, vtkRenderer* ren,
  vtkVolume* vol, const hvvtk::VolumeData& voxels, bool preview, int axis,
  const double viewIndex[3])
{
  const double sliceSpacing = this->GetSliceSpacing(axis, viewIndex);
  const int last = voxels.view.dims[axis] - 1;
  const int count = static_cast<int>(std::floor(last / sliceSpacing + 1e-9)) + 1;
  // Back to front for the preview's "over" blending: start at the far end of the stack.
  const bool towardsHigher = viewIndex[axis] > 0.0;
  const double first = (preview && towardsHigher) ? (count - 1) * sliceSpacing : 0.0;
  const double step = (preview && towardsHigher) ? -sliceSpacing : sliceSpacing;

  std::string fragment = preview ? vtkHybridVolumePreviewFS : vtkHybridVolumeSliceHitsFS;
  vtkShaderProgram::Substitute(fragment, "//HV::KeptRegion::Dec", vtkHybridVolumeKeptRegion);
  vtkShaderProgram* program = window->GetShaderCache()->ReadyShaderProgram(
    vtkHybridVolumeSlicesVS, fragment.c_str(), "");
  if (!program)
  {
    return "Cannot render the scalar slices: their shaders did not compile";
  }
  program->SetUniformi("clippingPlaneCount", this->ClippingPlaneCount);
  program->SetUniform4fv("clippingPlanes", 16, this->ClippingPlanes);
  program->SetUniformi("cropping", this->Cropping);
  program->SetUniform4fv("croppingAxes", 3, this->CroppingAxes);
  program->SetUniform3f("croppingLow", this->CroppingLow);
  program->SetUniform3f("croppingHigh", this->CroppingHigh);
  program->SetUniformi("croppingFlags", this->CroppingFlags);
  const glm::dmat4 indexToWorld = hvvtk::indexToWorld(vol, voxels);
  hvgl::setMatrixUniform(program, "indexToClip", hvvtk::worldToNdc(ren) * indexToWorld);
  hvgl::setMatrixUniform(program, "indexToWorld", indexToWorld);
  hvgl::setEyeDepthUniform(program, ren, indexToWorld);
  const glm::vec3 dims(voxels.view.dims);
  program->SetUniform3f("dims", &dims.x);
  program->SetUniformi("stackAxis", axis);
  program->SetUniformf("firstSlice", static_cast<float>(first));
  program->SetUniformf("sliceStep", static_cast<float>(step));
  program->SetUniformf("boxMargin", static_cast<float>(voxels.view.boxMargin));
  this->ScalarTexture->Activate();
  this->TransferTexture->Activate();
  program->SetUniformi("scalars", this->ScalarTexture->GetTextureUnit());
  program->SetUniformi("transfer", this->TransferTexture->GetTextureUnit());
  program->SetUniform2f("scalarToTable", this->ScalarToTable);
  if (preview)
  {
    vtkCamera* camera = ren->GetActiveCamera();
    const glm::mat3 worldToIndex(glm::inverse(glm::dmat3(indexToWorld)));
    float linear[9];
    for (int i = 0; i < 9; ++i)
    {
      linear[i] = worldToIndex[i / 3][i % 3];
    }
    program->SetUniformMatrix3x3("worldToIndex", linear);
    program->SetUniformf("sliceSpacing", static_cast<float>(sliceSpacing));
    program->SetUniformf(
      "unitDistance", static_cast<float>(vol->GetProperty()->GetScalarOpacityUnitDistance(0)));
    program->SetUniformi("parallelProjection", camera->GetParallelProjection() ? 1 : 0);
    const double* dop = camera->GetDirectionOfProjection();
    const double* eye = camera->GetPosition();
    const float direction[3] = { static_cast<float>(dop[0]), static_cast<float>(dop[1]),
      static_cast<float>(dop[2]) };
    const float position[3] = { static_cast<float>(eye[0]), static_cast<float>(eye[1]),
      static_cast<float>(eye[2]) };
    program->SetUniform3f("viewDirection", direction);
    program->SetUniform3f("cameraPosition", position);
  }
  else
  {
    program->SetUniformf("alphaTestThreshold", static_cast<float>(this->AlphaTestThreshold));
    program->SetUniformf("keptMargin", this->HitMargin);
  }
  this->SliceArray->Bind();
  glDrawArraysInstanced(GL_TRIANGLES, 0, 6, count);
  this->SliceArray->Release();
  this->ScalarTexture->Deactivate();
  this->TransferTexture->Deactivate();
  return std::string();
}

//------------------------------------------------------------------------------
void vtkHybridVolumeSlicePass::ReleaseGraphicsResources(vtkWindow* window)
{
  this->ScalarTexture->ReleaseGraphicsResources(window);
  this->TransferTexture->ReleaseGraphicsResources(window);
  this->SliceArray->ReleaseGraphicsResources();
  this->ScalarsUploaded = false;
  this->TransferUploaded = false;
}

//------------------------------------------------------------------------------
void vtkHybridVolumeSlicePass::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "ViewIndependentSampling: " << (this->ViewIndependentSampling ? "On" : "Off")
     << "\n";
  os << indent << "SampleBound: " << this->SampleBound << " voxels\n";
  os << indent << "AlphaTestThreshold: " << this->AlphaTestThreshold << "\n";
  os << indent << "Kept region: " << this->ClippingPlaneCount << " clipping planes, cropping "
     << (this->Cropping ? "on" : "off") << ", hit margin " << this->HitMargin << " voxels\n";
  os << indent << "ScalarsUploaded: " << (this->ScalarsUploaded ? "yes" : "no") << "\n";
  os << indent << "TransferUploaded: " << (this->TransferUploaded ? "yes" : "no") << "\n";
}
