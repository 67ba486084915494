// Print a VTK XML PolyData file (.vtp) as text, read with VTK's own reader,
// for the case tests:
//
//   vtpArrays <file.vtp>           one line per array: point|cell <name> <components> <tuples>
//   vtpArrays <file.vtp> <name>    its values, one tuple per line, 17 digits
//                                  (<name> "points": the point coordinates)
//
// Exits with 1 and a message naming the file (and the array) if either is missing.
#include <vtkCellData.h>
#include <vtkDataArray.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkXMLPolyDataReader.h>

#include <cstdio>
#include <string>

namespace {

void listArrays(const char* kind, vtkFieldData* fields)
{
    for (int k = 0; k < fields->GetNumberOfArrays(); ++k) {
        vtkDataArray* a = fields->GetArray(k);
        if (a) std::printf("%s %s %d %lld\n", kind, a->GetName(), a->GetNumberOfComponents(),
                           static_cast<long long>(a->GetNumberOfTuples()));
    }
}

void printValues(vtkDataArray* a)
{
    for (vtkIdType t = 0; t < a->GetNumberOfTuples(); ++t)
        for (int c = 0; c < a->GetNumberOfComponents(); ++c)
            std::printf("%.17g%c", a->GetComponent(t, c), c + 1 < a->GetNumberOfComponents() ? ' ' : '\n');
}

} // namespace

int main(int argc, char** argv)
{
    if (argc < 2 || argc > 3) {
        std::fprintf(stderr, "usage: vtpArrays <file.vtp> [array | points]\n");
        return 2;
    }
    vtkNew<vtkXMLPolyDataReader> reader;
    if (!reader->CanReadFile(argv[1])) {
        std::fprintf(stderr, "vtpArrays: cannot read '%s' as VTK XML PolyData\n", argv[1]);
        return 1;
    }
    reader->SetFileName(argv[1]);
    reader->Update();
    vtkPolyData* data = reader->GetOutput();
    if (argc == 2) {
        listArrays("point", data->GetPointData());
        listArrays("cell", data->GetCellData());
        return 0;
    }
    const std::string name = argv[2];
    vtkDataArray* a = name == "points" ? (data->GetPoints() ? data->GetPoints()->GetData() : nullptr)
                                       : data->GetPointData()->GetArray(name.c_str());
    if (!a) a = data->GetCellData()->GetArray(name.c_str());
    if (!a) {
        std::fprintf(stderr, "vtpArrays: '%s' has no array '%s'\n", argv[1], argv[2]);
        return 1;
    }
    printValues(a);
    return 0;
}
