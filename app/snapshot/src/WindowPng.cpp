#include <handson/snapshot/WindowPng.h>

#include <vtkNew.h>
#include <vtkPNGWriter.h>
#include <vtkRenderWindow.h>
#include <vtkWindowToImageFilter.h>

#include <filesystem>
#include <stdexcept>

namespace handson {

void writeWindowPng(vtkRenderWindow* window, const std::string& file, const std::string& what) {
    vtkNew<vtkWindowToImageFilter> grab;
    grab->SetInput(window);
    grab->ReadFrontBufferOff();
    grab->Update();
    vtkNew<vtkPNGWriter> png;
    png->SetFileName(file.c_str());
    png->SetInputConnection(grab->GetOutputPort());
    png->Write();
    if (png->GetErrorCode() != 0 || !std::filesystem::exists(file))
        throw std::runtime_error(what + ": cannot write " + file);
}

}  // namespace handson
