#include <handson/scenes/CadImport.h>
#include <handson/scenes/Json.h>

#include <BRepGProp.hxx>
#include <BRepMesh_IncrementalMesh.hxx>
#include <BRep_Tool.hxx>
#include <GProp_GProps.hxx>
#include <IGESCAFControl_Reader.hxx>
#include <IGESData_GlobalSection.hxx>
#include <IGESData_IGESModel.hxx>
#include <Message.hxx>
#include <Message_Messenger.hxx>
#include <Message_PrinterOStream.hxx>
#include <Poly_Triangulation.hxx>
#include <Quantity_Color.hxx>
#include <STEPCAFControl_Reader.hxx>
#include <STEPControl_Reader.hxx>
#include <Standard_Failure.hxx>
#include <TColStd_SequenceOfAsciiString.hxx>
#include <TDF_Label.hxx>
#include <TDF_LabelSequence.hxx>
#include <TDF_Tool.hxx>
#include <TDataStd_Name.hxx>
#include <TDocStd_Document.hxx>
#include <TopExp_Explorer.hxx>
#include <TopLoc_Location.hxx>
#include <TopoDS.hxx>
#include <TopoDS_Face.hxx>
#include <TopoDS_Shape.hxx>
#include <XCAFApp_Application.hxx>
#include <XCAFDoc_ColorTool.hxx>
#include <XCAFDoc_DocumentTool.hxx>
#include <XCAFDoc_ShapeTool.hxx>
#include <gp_Quaternion.hxx>
#include <gp_Trsf.hxx>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <mutex>

namespace handson {

namespace {

[[noreturn]] void fail(const std::string& path, const std::string& what) {
    throw SceneError(path, 0, 0, "", what);
}

std::string lower(std::string s) {
    std::transform(s.begin(), s.end(), s.begin(),
                   [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
    return s;
}

std::string extension(const std::string& path) {
    return lower(std::filesystem::path(path).extension().string());
}

// metres per unit of a declared length unit, 0 when unknown
double metresPer(const std::string& name) {
    const std::string n = lower(name);
    if (n == "mm" || n == "millimetre" || n == "millimeter" || n == "millimetres") return 0.001;
    if (n == "cm" || n == "centimetre" || n == "centimeter") return 0.01;
    if (n == "m" || n == "metre" || n == "meter") return 1.0;
    if (n == "in" || n == "inch" || n == "inches") return 0.0254;
    if (n == "ft" || n == "foot" || n == "feet") return 0.3048;
    if (n == "um" || n == "micron" || n == "micrometre" || n == "micrometer") return 1e-6;
    if (n == "km" || n == "kilometre" || n == "kilometer") return 1000.0;
    if (n == "mil") return 0.0254e-3;
    return 0.0;
}

// OpenCASCADE prints its translators' progress on stdout: kept off it (once for the process)
void quietTranslators() {
    static std::once_flag once;
    std::call_once(once, [] {
        const Handle(Message_Messenger)& m = Message::DefaultMessenger();
        m->RemovePrinters(STANDARD_TYPE(Message_PrinterOStream));
    });
}

std::string utf8(const TCollection_ExtendedString& s) {
    std::string out(static_cast<std::size_t>(s.LengthOfCString()) + 1, '\0');
    Standard_PCharacter p = out.data();
    const Standard_Integer n = s.ToUTF8CString(p);
    out.resize(static_cast<std::size_t>(std::max(n, 0)));
    return out;
}

std::string nameOf(const TDF_Label& label) {
    Handle(TDataStd_Name) n;
    if (label.FindAttribute(TDataStd_Name::GetID(), n)) return utf8(n->Get());
    return {};
}

// What the file's first and last bytes say it is, before the translator reads it: the checks
// a translator makes late or not at all (a truncated STEP file reads as far as it goes)
std::string checkText(const std::string& path, const std::string& format,
                      const CadImportOptions& options) {
    std::error_code ec;
    if (!std::filesystem::exists(path, ec)) fail(path, "no such file");
    if (std::filesystem::is_directory(path, ec)) fail(path, "is a folder, not a CAD file");
    const std::uintmax_t size = std::filesystem::file_size(path, ec);
    if (ec) fail(path, "cannot be read: " + ec.message());
    if (size == 0) fail(path, "the file is empty");
    if (size > options.maxFileBytes)
        fail(path, "the file is " + std::to_string(size >> 20) + " MB, more than the " +
                       std::to_string(options.maxFileBytes >> 20) +
                       " MB an import reads (CadImportOptions::maxFileBytes)");
    std::ifstream in(path, std::ios::binary);
    if (!in) fail(path, "cannot be opened");
    std::string head(std::min<std::uintmax_t>(size, 65536), '\0');
    in.read(head.data(), static_cast<std::streamsize>(head.size()));
    std::string tail(std::min<std::uintmax_t>(size, 4096), '\0');
    in.seekg(static_cast<std::streamoff>(size - tail.size()));
    in.read(tail.data(), static_cast<std::streamsize>(tail.size()));
    if (head.find('\0') != std::string::npos)
        fail(path, "a binary file, not a " + std::string(format == "step" ? "STEP" : "IGES") +
                       " text file (is it another format with the wrong name?)");
    if (format == "step") {
        std::size_t start = head.compare(0, 3, "\xEF\xBB\xBF") == 0 ? 3 : 0;
        while (start < head.size() && std::isspace(static_cast<unsigned char>(head[start])))
            ++start;
        if (head.compare(start, 13, "ISO-10303-21;") != 0)
            fail(path, "not a STEP file: it does not begin with ISO-10303-21;");
        if (tail.find("END-ISO-10303-21;") == std::string::npos)
            fail(path, "truncated: the STEP file does not end with END-ISO-10303-21;");
        // the schema the header names (AP203: CONFIG_CONTROL_DESIGN; AP214:
        // AUTOMOTIVE_DESIGN; AP242: AP242_MANAGED_MODEL_BASED_3D_ENGINEERING)
        const std::size_t s = head.find("FILE_SCHEMA");
        if (s == std::string::npos) return {};
        const std::size_t q = head.find('\'', s);
        const std::size_t e = q == std::string::npos ? q : head.find('\'', q + 1);
        return e == std::string::npos ? std::string() : head.substr(q + 1, e - q - 1);
    }
    // IGES: 80-column records, the section letter in column 73; the last is the terminate
    // section (T)
    const auto section = [](const std::string& text, std::size_t lineStart) {
        return lineStart + 72 < text.size() ? text[lineStart + 72] : '\0';
    };
    if (section(head, 0) != 'S' && section(head, 0) != 'G')
        fail(path,
             "not an IGES file: its first record has no start (S) section letter in "
             "column 73");
    std::size_t end = tail.find_last_not_of("\r\n \t");
    if (end == std::string::npos) fail(path, "truncated: the IGES file ends in blank lines");
    const std::size_t lineStart = tail.find_last_of('\n', end);
    const std::size_t first = lineStart == std::string::npos ? 0 : lineStart + 1;
    if (section(tail, first) != 'T')
        fail(path, "truncated: the IGES file does not end with its terminate (T) record");
    return {};
}

// the faces of `shape` as one mesh (its own frame, OpenCASCADE's millimetres times `scale`),
// welded where the faces meet
RenderMesh meshOf(const TopoDS_Shape& shape, double scale, std::size_t* failedFaces) {
    RenderMesh m;
    std::map<std::array<long long, 3>, int> welded;
    const auto index = [&](const gp_Pnt& p) {
        const Vec3 v(p.X() * scale, p.Y() * scale, p.Z() * scale);
        // a nanometre grid: the nodes BRepMesh puts on an edge shared by two faces coincide
        const std::array<long long, 3> key{std::llround(v.x() * 1e9), std::llround(v.y() * 1e9),
                                           std::llround(v.z() * 1e9)};
        const auto [it, fresh] = welded.emplace(key, static_cast<int>(m.vertices.size()));
        if (fresh) m.vertices.push_back(v);
        return it->second;
    };
    for (TopExp_Explorer f(shape, TopAbs_FACE); f.More(); f.Next()) {
        const TopoDS_Face& face = TopoDS::Face(f.Current());
        TopLoc_Location where;
        const Handle(Poly_Triangulation) tri = BRep_Tool::Triangulation(face, where);
        if (tri.IsNull() || tri->NbTriangles() == 0) {
            ++*failedFaces;
            continue;
        }
        const gp_Trsf& t = where.Transformation();
        std::vector<int> nodes(static_cast<std::size_t>(tri->NbNodes()) + 1);
        for (Standard_Integer i = 1; i <= tri->NbNodes(); ++i)
            nodes[static_cast<std::size_t>(i)] = index(tri->Node(i).Transformed(t));
        const bool reversed = face.Orientation() == TopAbs_REVERSED;
        for (Standard_Integer i = 1; i <= tri->NbTriangles(); ++i) {
            Standard_Integer a = 0, b = 0, c = 0;
            tri->Triangle(i).Get(a, b, c);
            if (reversed) std::swap(b, c);
            const std::array<int, 3> tr{nodes[static_cast<std::size_t>(a)],
                                        nodes[static_cast<std::size_t>(b)],
                                        nodes[static_cast<std::size_t>(c)]};
            if (tr[0] == tr[1] || tr[1] == tr[2] || tr[0] == tr[2]) continue;  // degenerate
            m.triangles.push_back(tr);
        }
    }
    return m;
}

class Walker {
  public:
    Walker(const std::string& path, const CadImportOptions& options, CadAssembly& out,
           Handle(XCAFDoc_ColorTool) colours, double scale)
        : path_(path), options_(options), out_(out), colours_(std::move(colours)), scale_(scale) {}

    void visit(const TDF_Label& label, const TopLoc_Location& parent, const std::string& above,
               const std::optional<std::array<double, 3>>& inherited) {
        TDF_Label proto = label;
        TopLoc_Location where = parent;
        if (XCAFDoc_ShapeTool::IsReference(label)) {
            XCAFDoc_ShapeTool::GetReferredShape(label, proto);
            where = parent * XCAFDoc_ShapeTool::GetLocation(label);
        }
        std::string name = nameOf(label);
        const std::string product = nameOf(proto);
        // an instance named only by a number or a label reference says nothing: its product's
        // name
        const bool anonymous = name.empty() || name.rfind("=>", 0) == 0 ||
                               std::all_of(name.begin(), name.end(), [](char c) {
                                   return std::isdigit(static_cast<unsigned char>(c));
                               });
        if (anonymous) name = product;
        if (name.empty()) name = "part";
        const std::string here = above.empty() ? name : above + "/" + name;
        std::optional<std::array<double, 3>> colour = colourOf(label);
        if (!colour) colour = colourOf(proto);
        if (!colour) colour = inherited;
        if (XCAFDoc_ShapeTool::IsAssembly(proto)) {
            TDF_LabelSequence components;
            XCAFDoc_ShapeTool::GetComponents(proto, components);
            for (Standard_Integer i = 1; i <= components.Length(); ++i)
                visit(components.Value(i), where, here, colour);
            return;
        }
        if (++out_.instances > options_.maxInstances)
            fail(path_, "more than " + std::to_string(options_.maxInstances) +
                            " instances in the assembly (CadImportOptions::maxInstances): "
                            "import a sub-assembly");
        const TopoDS_Shape shape = XCAFDoc_ShapeTool::GetShape(proto);
        const std::vector<Solid>& solids = solidsOf(proto, shape, colour);
        gp_Trsf t = where.Transformation();
        const bool rigid = std::abs(t.ScaleFactor() - 1.0) < 1e-9 && !t.IsNegative();
        for (std::size_t k = 0; k < solids.size(); ++k) {
            const Solid& s = solids[k];
            CadPart part;
            part.name = solids.size() > 1 ? name + "-" + std::to_string(k + 1) : name;
            part.product = product.empty() ? name : product;
            part.path = here;
            part.colour = s.colour ? s.colour : colour;
            part.solidIndex = k;
            part.volume = s.volume;
            if (rigid) {
                const gp_Quaternion q = t.GetRotation();
                part.pose.rotation = Quat(q.W(), q.X(), q.Y(), q.Z()).normalized();
                const gp_XYZ p = t.TranslationPart();
                part.pose.position = Vec3(p.X(), p.Y(), p.Z()) * scale_;
                part.mesh = s.mesh;
            } else {
                // a mirrored or scaled instance: its own mesh, the placement baked in
                auto baked = std::make_shared<RenderMesh>(*s.mesh);
                for (Vec3& v : baked->vertices) {
                    gp_Pnt p(v.x() / scale_, v.y() / scale_, v.z() / scale_);
                    p.Transform(t);
                    v = Vec3(p.X(), p.Y(), p.Z()) * scale_;
                }
                if (t.IsNegative()) {
                    for (auto& tr : baked->triangles)
                        std::swap(tr[1], tr[2]);
                }
                part.volume *= std::pow(std::abs(t.ScaleFactor()), 3);
                part.mesh = std::move(baked);
                out_.warnings.push_back(here +
                                        ": a mirrored or scaled instance, meshed on its own");
            }
            out_.parts.push_back(std::move(part));
        }
    }

  private:
    struct Solid {
        std::shared_ptr<const RenderMesh> mesh;
        double volume = 0.0;
        std::optional<std::array<double, 3>> colour;
    };

    std::optional<std::array<double, 3>> colourOf(const TDF_Label& label) const {
        Quantity_Color c;
        if (colours_->GetColor(label, XCAFDoc_ColorSurf, c) ||
            colours_->GetColor(label, XCAFDoc_ColorGen, c))
            return std::array<double, 3>{c.Red(), c.Green(), c.Blue()};
        return std::nullopt;
    }
    std::optional<std::array<double, 3>> colourOf(const TopoDS_Shape& shape) const {
        Quantity_Color c;
        if (colours_->GetColor(shape, XCAFDoc_ColorSurf, c) ||
            colours_->GetColor(shape, XCAFDoc_ColorGen, c))
            return std::array<double, 3>{c.Red(), c.Green(), c.Blue()};
        return std::nullopt;
    }

    // the product's solids (or, with none, its surfaces as one), meshed once per product
    const std::vector<Solid>& solidsOf(const TDF_Label& proto, const TopoDS_Shape& shape,
                                       const std::optional<std::array<double, 3>>& colour) {
        TCollection_AsciiString entry;
        TDF_Tool::Entry(proto, entry);
        const std::string key = entry.ToCString();
        const auto found = products_.find(key);
        if (found != products_.end()) return found->second;
        ++out_.products;
        std::vector<TopoDS_Shape> pieces;
        for (TopExp_Explorer e(shape, TopAbs_SOLID); e.More(); e.Next())
            pieces.push_back(e.Current());
        if (pieces.empty() && TopExp_Explorer(shape, TopAbs_FACE).More()) pieces.push_back(shape);
        std::vector<Solid> solids;
        for (const TopoDS_Shape& piece : pieces) {
            // the tolerances in OpenCASCADE's millimetres
            const double chordal = options_.chordalTolerance / scale_;
            BRepMesh_IncrementalMesh mesher(piece, chordal, Standard_False,
                                            degToRad(options_.angularToleranceDeg), Standard_False);
            std::size_t failedFaces = 0;
            Solid s;
            auto mesh = std::make_shared<RenderMesh>(meshOf(piece, scale_, &failedFaces));
            if (failedFaces > 0)
                out_.warnings.push_back(nameOf(proto) + ": " + std::to_string(failedFaces) +
                                        " faces could not be meshed and are missing");
            if (mesh->triangles.empty()) continue;
            triangles_ += mesh->triangles.size();
            if (triangles_ > options_.maxTriangles)
                fail(path_, "the tessellation exceeds " + std::to_string(options_.maxTriangles) +
                                " triangles (CadImportOptions::maxTriangles): raise the chordal "
                                "tolerance");
            GProp_GProps props;
            BRepGProp::VolumeProperties(piece, props);
            s.volume = std::abs(props.Mass()) * scale_ * scale_ * scale_;
            s.colour = colourOf(piece);
            if (!s.colour) {
                TopExp_Explorer f(piece, TopAbs_FACE);
                if (f.More()) s.colour = colourOf(f.Current());
            }
            if (!s.colour) s.colour = colour;
            s.mesh = std::move(mesh);
            solids.push_back(std::move(s));
        }
        return products_.emplace(key, std::move(solids)).first->second;
    }

    const std::string& path_;
    const CadImportOptions& options_;
    CadAssembly& out_;
    Handle(XCAFDoc_ColorTool) colours_;
    double scale_;
    std::map<std::string, std::vector<Solid>> products_;
    std::size_t triangles_ = 0;
};

}  // namespace

bool isCadFile(const std::string& path) {
    const std::string e = extension(path);
    return e == ".step" || e == ".stp" || e == ".p21" || e == ".iges" || e == ".igs";
}

CadAssembly importCad(const std::string& path, const CadImportOptions& options) {
    if (!isCadFile(path)) fail(path, "not a CAD file name (.step, .stp, .p21, .iges, .igs)");
    if (!(options.chordalTolerance > 0.0) || !(options.angularToleranceDeg > 0.0))
        fail(path, "the tessellation's tolerances must be positive");
    if (options.unit && !(*options.unit > 0.0)) fail(path, "the unit must be positive");
    CadAssembly out;
    out.file = path;
    const std::string e = extension(path);
    out.format = e == ".iges" || e == ".igs" ? "iges" : "step";
    out.schema = checkText(path, out.format, options);
    quietTranslators();

    try {
        Handle(TDocStd_Document) doc;
        XCAFApp_Application::GetApplication()->NewDocument("MDTV-XCAF", doc);
        std::string declared;
        if (out.format == "step") {
            STEPCAFControl_Reader reader;
            reader.SetColorMode(Standard_True);
            reader.SetNameMode(Standard_True);
            reader.SetLayerMode(Standard_False);
            if (reader.ReadFile(path.c_str()) != IFSelect_RetDone)
                fail(path, "the STEP translator cannot read it (not valid ISO 10303-21)");
            TColStd_SequenceOfAsciiString lengths, angles, solidAngles;
            reader.ChangeReader().FileUnits(lengths, angles, solidAngles);
            if (lengths.Length() > 0) declared = lengths.Value(1).ToCString();
            if (!reader.Transfer(doc)) fail(path, "the STEP translator found no shape in it");
        } else {
            IGESCAFControl_Reader reader;
            reader.SetColorMode(Standard_True);
            reader.SetNameMode(Standard_True);
            reader.SetLayerMode(Standard_False);
            if (reader.ReadFile(path.c_str()) != IFSelect_RetDone)
                fail(path, "the IGES translator cannot read it");
            const Handle(IGESData_IGESModel) model =
                Handle(IGESData_IGESModel)::DownCast(reader.Model());
            if (!model.IsNull() && !model->GlobalSection().UnitName().IsNull())
                declared = model->GlobalSection().UnitName()->ToCString();
            if (!reader.Transfer(doc)) fail(path, "the IGES translator found no shape in it");
        }
        const double declaredMetres = metresPer(declared);
        out.fileUnit = declaredMetres == 0.001    ? "mm"
                       : declaredMetres == 0.01   ? "cm"
                       : declaredMetres == 1.0    ? "m"
                       : declaredMetres == 0.0254 ? "inch"
                       : declaredMetres == 0.3048 ? "ft"
                       : declaredMetres == 1e-6   ? "um"
                                                  : lower(declared);
        if (declared.empty()) {
            out.fileUnit = "mm (not declared)";
        } else if (declaredMetres == 0.0 && !options.unit) {
            out.warnings.push_back("the file's length unit \"" + declared +
                                   "\" is not known: taken as millimetres");
        }
        // the translators give millimetres whatever the file's unit; an override says the
        // file's numbers are really in another unit
        const double fileMetres = declaredMetres > 0.0 ? declaredMetres : 0.001;
        out.unit = options.unit ? *options.unit : fileMetres;
        const double scale = 0.001 * out.unit / fileMetres;

        Handle(XCAFDoc_ShapeTool) shapes = XCAFDoc_DocumentTool::ShapeTool(doc->Main());
        Handle(XCAFDoc_ColorTool) colours = XCAFDoc_DocumentTool::ColorTool(doc->Main());
        TDF_LabelSequence roots;
        shapes->GetFreeShapes(roots);
        Walker walk(path, options, out, colours, scale);
        for (Standard_Integer i = 1; i <= roots.Length(); ++i)
            walk.visit(roots.Value(i), TopLoc_Location(), "", std::nullopt);
        XCAFApp_Application::GetApplication()->Close(doc);
    } catch (const Standard_Failure& f) {
        fail(path, std::string("OpenCASCADE failed reading it: ") + f.GetMessageString());
    }
    if (out.parts.empty()) fail(path, "no solid or surface in it to make a part of");
    return out;
}

}  // namespace handson
