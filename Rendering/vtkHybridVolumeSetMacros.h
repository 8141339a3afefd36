// Set macros of the module's classes for floating-point settings that a value which is not a
// number must not reach.
#ifndef vtkHybridVolumeSetMacros_h
#define vtkHybridVolumeSetMacros_h

#include "vtkSetGet.h"

#include <cmath> // For std::isnan, std::isfinite

/**
 * vtkSetClampMacro for a floating-point setting, refusing a value that is not a number:
 * vtkSetClampMacro stores NaN (it compares false with both bounds), and the renderer would then
 * read the setting as something else (a threshold that is NaN is no threshold). Here NaN is an
 * error (vtkErrorMacro) and the setting keeps its value; anything else, infinities included, is
 * clamped to [min, max] as vtkSetClampMacro does. Also Get<name>MinValue and Get<name>MaxValue.
 */
#define hvSetClampNumberMacro(name, type, min, max)                                               \
  virtual void Set##name(type _arg)                                                                \
  {                                                                                                \
    if (std::isnan(_arg))                                                                          \
    {                                                                                              \
      vtkErrorMacro(<< "Set" #name ": the value is not a number; " #name " stays "               \
                    << this->name << ".");                                                         \
      return;                                                                                      \
    }                                                                                              \
    vtkDebugMacro(<< " setting " #name " to " << _arg);                                            \
    const type clamped = (_arg < min ? min : (_arg > max ? max : _arg));                           \
    if (this->name != clamped)                                                                     \
    {                                                                                              \
      this->name = clamped;                                                                        \
      this->Modified();                                                                            \
    }                                                                                              \
  }                                                                                                \
  virtual type Get##name##MinValue() { return min; }                                               \
  virtual type Get##name##MaxValue() { return max; }

/**
 * vtkSetMacro for a floating-point setting without bounds that must be finite: NaN or an
 * infinity is an error (vtkErrorMacro) and the setting keeps its value.
 */
#define hvSetFiniteMacro(name, type)                                                               \
  virtual void Set##name(type _arg)                                                                \
  {                                                                                                \
    if (!std::isfinite(_arg))                                                                      \
    {                                                                                              \
      vtkErrorMacro(<< "Set" #name ": the value " << _arg << " is not finite; " #name " stays "   \
                    << this->name << ".");                                                         \
      return;                                                                                      \
    }                                                                                              \
    vtkDebugMacro(<< " setting " #name " to " << _arg);                                            \
    if (this->name != _arg)                                                                        \
    {                                                                                              \
      this->name = _arg;                                                                           \
      this->Modified();                                                                            \
    }                                                                                              \
  }

#endif
