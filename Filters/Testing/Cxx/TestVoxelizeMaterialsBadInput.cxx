// Bad input to vtkVoxelizeMaterialsFilter and vtkAssignMaterialFilter: each
// case must give a VTK error naming the cause and an empty output, never
// modify the inputs, and the next good run must work.
#include "vtkAssignMaterialFilter.h"
#include "vtkCellArray.h"
#include "vtkCommand.h"
#include "vtkDoubleArray.h"
#include "vtkExecutive.h"
#include "vtkFieldData.h"
#include "vtkImageData.h"
#include "vtkNew.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkVoxelizeMaterialsFilter.h"

#include "rsSceneTestUtilities.h"
#include "rsTestUtilities.h"

#include <cstdio>
#include <functional>
#include <string>

namespace
{
/** A tetrahedron; `flip` reverses one face, `fin` adds a fourth triangle on an edge. */
vtkSmartPointer<vtkPolyData> Tetrahedron(bool flip, bool fin, bool open)
{
  auto pd = vtkSmartPointer<vtkPolyData>::New();
  vtkNew<vtkPoints> pts;
  pts->InsertNextPoint(-0.3, -0.3, -0.3);
  pts->InsertNextPoint(0.3, -0.3, -0.3);
  pts->InsertNextPoint(0.0, 0.3, -0.3);
  pts->InsertNextPoint(0.0, 0.0, 0.3);
  pts->InsertNextPoint(0.0, -0.4, 0.4);
  vtkNew<vtkCellArray> polys;
  const vtkIdType faces[4][3] = { { 0, 2, 1 }, { 0, 1, 3 }, { 1, 2, 3 }, { 2, 0, 3 } };
  for (int f = 0; f < 4; ++f)
  {
    if (open && f == 3)
    {
      continue;
    }
    if (flip && f == 2)
    {
      const vtkIdType r[3] = { faces[f][0], faces[f][2], faces[f][1] };
      polys->InsertNextCell(3, r);
    }
    else
    {
      polys->InsertNextCell(3, faces[f]);
    }
  }
  if (fin)
  {
    const vtkIdType extra[3] = { 0, 1, 4 };
    polys->InsertNextCell(3, extra);
  }
  pd->SetPoints(pts);
  pd->SetPolys(polys);
  return pd;
}

/** A captured message, printable without ctest's failure pattern "ERROR: ". */
std::string Quiet(std::string text)
{
  for (std::size_t p = text.find("ERROR: "); p != std::string::npos; p = text.find("ERROR: "))
  {
    text.replace(p, 7, "(error) ");
  }
  return text;
}

struct Case
{
  const char* Name;
  const char* Expect; // a phrase of the error message
  std::function<void(vtkVoxelizeMaterialsFilter*)> Setup;
};
}

int TestVoxelizeMaterialsBadInput(int, char*[])
{
  bool ok = true;
  auto good = rsscene::Sphere(0.3, 0, 0, 0, 32);
  const vtkMTimeType goodTime = good->GetMTime();

  // A sphere with one triangle removed (open).
  auto openSphere = vtkSmartPointer<vtkPolyData>::New();
  {
    openSphere->SetPoints(good->GetPoints());
    vtkNew<vtkCellArray> polys;
    vtkIdType npts;
    const vtkIdType* ids;
    vtkCellArray* src = good->GetPolys();
    bool first = true;
    for (src->InitTraversal(); src->GetNextCell(npts, ids);)
    {
      if (!first)
      {
        polys->InsertNextCell(npts, ids);
      }
      first = false;
    }
    openSphere->SetPolys(polys);
  }
  auto lines = vtkSmartPointer<vtkPolyData>::New();
  {
    lines->SetPoints(good->GetPoints());
    vtkNew<vtkCellArray> cells;
    const vtkIdType l[2] = { 0, 1 };
    cells->InsertNextCell(2, l);
    lines->SetLines(cells);
  }
  auto withField = [&](const char* name, int comps, double value)
  {
    auto pd = vtkSmartPointer<vtkPolyData>::New();
    pd->ShallowCopy(good);
    vtkNew<vtkFieldData> fd;
    vtkNew<vtkDoubleArray> a;
    a->SetName(name);
    a->SetNumberOfComponents(comps);
    a->SetNumberOfTuples(1);
    for (int c = 0; c < comps; ++c)
    {
      a->SetComponent(0, c, value);
    }
    fd->AddArray(a);
    pd->SetFieldData(fd);
    return pd;
  };
  auto textured = vtkSmartPointer<vtkPolyData>::New();
  {
    vtkNew<vtkAssignMaterialFilter> assign;
    assign->SetInputData(good);
    assign->UseTextureOn();
    assign->Update();
    textured->ShallowCopy(assign->GetOutput());
  }

  const std::vector<Case> cases = {
    { "open sphere", "is open",
      [&](vtkVoxelizeMaterialsFilter* f) { f->SetInputData(openSphere); } },
    { "open tetrahedron", "is open",
      [&](vtkVoxelizeMaterialsFilter* f) { f->SetInputData(Tetrahedron(false, false, true)); } },
    { "non-manifold edge", "non-manifold",
      [&](vtkVoxelizeMaterialsFilter* f) { f->SetInputData(Tetrahedron(false, true, false)); } },
    { "flipped face", "not consistently oriented",
      [&](vtkVoxelizeMaterialsFilter* f) { f->SetInputData(Tetrahedron(true, false, false)); } },
    { "lines only", "has no polygons",
      [&](vtkVoxelizeMaterialsFilter* f) { f->SetInputData(lines); } },
    { "second input open", "Input mesh 1",
      [&](vtkVoxelizeMaterialsFilter* f)
      {
        f->SetInputData(good);
        f->AddInputData(openSphere);
      } },
    { "flat bounds", "Bounds must be finite with min < max",
      [&](vtkVoxelizeMaterialsFilter* f)
      {
        f->SetInputData(good);
        f->SetBounds(-1, 1, -1, 1, 0.5, 0.5);
      } },
    { "dimensions 1", "Dimensions must be in [2, 2048]",
      [&](vtkVoxelizeMaterialsFilter* f)
      {
        f->SetInputData(good);
        f->SetDimensions(8, 1, 8);
      } },
    { "texture missing", "uses the volumetric texture",
      [&](vtkVoxelizeMaterialsFilter* f) { f->SetInputData(textured); } },
    { "2-component sigma_s", "field-data array 'sigma_s'",
      [&](vtkVoxelizeMaterialsFilter* f) { f->SetInputData(withField("sigma_s", 2, 1.0)); } },
    { "negative sigma_a", "non-negative",
      [&](vtkVoxelizeMaterialsFilter* f) { f->SetInputData(withField("sigma_a", 3, -1.0)); } },
    { "index below 1", "refractive index",
      [&](vtkVoxelizeMaterialsFilter* f) { f->SetInputData(withField("n", 1, 0.5)); } },
    { "NaN sigma_s", "finite",
      [&](vtkVoxelizeMaterialsFilter* f)
      { f->SetInputData(withField("sigma_s", 3, std::nan(""))); } },
  };

  vtkNew<vtkVoxelizeMaterialsFilter> filter;
  vtkNew<rstest::ErrorObserver> obs;
  filter->AddObserver(vtkCommand::ErrorEvent, obs);
  filter->AddObserver(vtkCommand::WarningEvent, obs);
  filter->GetExecutive()->AddObserver(vtkCommand::ErrorEvent, obs);
  for (const Case& c : cases)
  {
    filter->RemoveAllInputs();
    filter->SetDimensions(16, 16, 16);
    filter->SetBounds(0, -1, 0, -1, 0, -1);
    // A good run first, so that a stale output would show.
    filter->SetInputData(good);
    filter->Update();
    if (filter->GetOutput()->GetNumberOfPoints() != 16 * 16 * 16 || obs->ErrorCount)
    {
      std::printf(
        "ERROR: before '%s': the good run failed: %s\n", c.Name, Quiet(obs->Errors).c_str());
      ok = false;
    }
    obs->Clear();
    filter->RemoveAllInputs();
    c.Setup(filter);
    filter->Update();
    const vtkIdType np = filter->GetOutput()->GetNumberOfPoints();
    const bool named = obs->Errors.find(c.Expect) != std::string::npos;
    std::printf("%s: %d error(s), output points %lld: %s", c.Name, obs->ErrorCount,
      static_cast<long long>(np), Quiet(obs->Errors).c_str());
    if (obs->ErrorCount < 1 || !named || np != 0)
    {
      std::printf("ERROR: '%s' gave %d errors (expected one containing '%s') and %lld output "
                  "points (expected 0)\n",
        c.Name, obs->ErrorCount, c.Expect, static_cast<long long>(np));
      ok = false;
    }
    obs->Clear();
  }
  if (good->GetMTime() != goodTime || good->GetFieldData()->GetNumberOfArrays() != 0)
  {
    std::printf("ERROR: the input mesh was modified\n");
    ok = false;
  }

  // Abort: a progress observer aborts the run; the output is empty, and the
  // next run is complete.
  {
    class AbortAtHalf : public vtkCommand
    {
    public:
      static AbortAtHalf* New() { return new AbortAtHalf; }
      void Execute(vtkObject* caller, unsigned long, void* data) override
      {
        if (this->Armed && *static_cast<double*>(data) >= 0.5)
        {
          static_cast<vtkAlgorithm*>(caller)->SetAbortExecute(1);
        }
      }
      bool Armed = true;
    };
    vtkNew<AbortAtHalf> abort;
    vtkNew<vtkVoxelizeMaterialsFilter> vox;
    vox->SetInputData(good);
    vox->SetDimensions(24, 24, 24);
    vox->AddObserver(vtkCommand::ProgressEvent, abort);
    vox->Update();
    const vtkIdType aborted = vox->GetOutput()->GetNumberOfPoints();
    abort->Armed = false;
    vox->SetSamplesPerAxis(3); // a change, so that the filter runs again
    vox->Update();
    const vtkIdType next = vox->GetOutput()->GetNumberOfPoints();
    std::printf("abort at half way: %lld output points; next run %lld\n",
      static_cast<long long>(aborted), static_cast<long long>(next));
    if (aborted != 0 || next != 24 * 24 * 24)
    {
      std::printf("ERROR: aborting gave %lld points (expected 0), the next run %lld\n",
        static_cast<long long>(aborted), static_cast<long long>(next));
      ok = false;
    }
  }

  // Assign Material: the input's field data stays untouched; a bad value is an error.
  {
    vtkNew<vtkAssignMaterialFilter> assign;
    assign->AddObserver(vtkCommand::ErrorEvent, obs);
    assign->GetExecutive()->AddObserver(vtkCommand::ErrorEvent, obs);
    assign->SetInputData(good);
    assign->SetScattering(2, 3, 4);
    assign->Update();
    vtkFieldData* fd = assign->GetOutput()->GetFieldData();
    vtkDataArray* ss = fd->GetArray("sigma_s");
    if (!ss || ss->GetComponent(0, 1) != 3.0 || !fd->GetArray("sigma_a") || !fd->GetArray("n") ||
      !fd->GetArray("density_noise") || !fd->GetArray("density_texture") ||
      good->GetFieldData()->GetNumberOfArrays() != 0 || good->GetMTime() != goodTime ||
      assign->GetOutput()->GetNumberOfCells() != good->GetNumberOfCells())
    {
      std::printf("ERROR: Assign Material did not add its arrays or modified its input\n");
      ok = false;
    }
    assign->SetAbsorption(0.1, -1.0, 0.1);
    assign->Update();
    if (obs->ErrorCount != 1 || assign->GetOutput()->GetNumberOfPoints() != 0)
    {
      std::printf(
        "ERROR: Assign Material accepted a negative absorption (%d errors)\n", obs->ErrorCount);
      ok = false;
    }
    std::printf("Assign Material, negative absorption: %s", Quiet(obs->Errors).c_str());
  }
  return !ok;
}
