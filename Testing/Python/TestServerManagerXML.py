"""Review of the plugin's server-manager XML (plain python3, no ParaView).

    python3 TestServerManagerXML.py PLUGIN_DIR

For Plugin/RefractiveScattering.xml and Plugin/RefractiveScatteringRepresentation.xml:
every property has a non-empty <Documentation>; every settable vector
property has default_values and its documentation states the default
("Default"); every settable property of the filter is in exactly one
PropertyGroup, and the groups are the documented ones; the advanced settings
(device, seed, ray history, step size, smoothing, the lattice's controls)
are behind the gear (panel_visibility="advanced"); the array properties use
domains restricted to 1- or 3-component (material) and 1-component (index)
arrays; the key light's group uses ParaView's InteractiveLight widget with the
functions it needs; the filter's hints show port 0 with the "Refractive
Scattering" representation and port 1 in no view; the representation is
offered for vtkImageData (UniformGridRepresentation). Prints
"server-manager XML: OK".
"""
import os
import sys
import xml.etree.ElementTree as ET

plugin = sys.argv[1]
failures = []


def check(ok, what):
    print(("ok     " if ok else "FAILED ") + what)
    if not ok:
        failures.append(what)


def properties(proxy):
    return [p for p in proxy if p.tag.endswith("Property") and p.tag != "PropertyGroup"]


def settable(p):
    return p.get("information_only") != "1" and p.get("is_internal") != "1"


filters = ET.parse(os.path.join(plugin, "RefractiveScattering.xml")).getroot()
reprs = ET.parse(os.path.join(plugin, "RefractiveScatteringRepresentation.xml")).getroot()
proxies = [p for root in (filters, reprs) for p in root.iter()
           if p.tag in ("SourceProxy", "RepresentationProxy")]
check(len(proxies) == 2, "two proxies (filter, representation)")
for proxy in proxies:
    pname = proxy.get("name")
    undocumented, nodefault, unstated = [], [], []
    for p in properties(proxy):
        doc = p.find("Documentation")
        text = " ".join((doc.text or "").split()) if doc is not None else ""
        if not text:
            undocumented.append(p.get("name"))
        if not settable(p) or p.tag in ("InputProperty", "ProxyProperty"):
            continue
        if p.get("number_of_elements") != "0" and p.get("default_values") is None:
            nodefault.append(p.get("name"))
        if "default" not in text.lower():
            unstated.append(p.get("name"))
    check(not undocumented, "%s: every property documented %s" % (pname, undocumented or ""))
    check(not nodefault, "%s: every setting has default_values %s" % (pname, nodefault or ""))
    check(not unstated, "%s: every setting's documentation states its default %s" %
          (pname, unstated or ""))

f = next(p for p in proxies if p.get("name") == "RefractiveScattering")
groups = [g for g in f.findall("PropertyGroup")]
labels = [g.get("label") for g in groups]
check(labels == ["Material arrays", "Lights", "Key light", "Additional lights", "Algorithm",
                 "Multiple scattering", "Camera", "Ground plane", "Environment", "Advanced"],
      "filter groups %s" % labels)
members = [m.get("name") for g in groups for m in g.findall("Property")]
names = [p.get("name") for p in properties(f) if settable(p) and p.tag != "InputProperty"]
missing = [n for n in names if members.count(n) != 1]
check(not missing, "every filter setting in exactly one group %s" % (missing or ""))
advanced = {p.get("name") for p in properties(f) if p.get("panel_visibility") == "advanced"}
expected = {"Device", "RandomSeed", "RayHistoryLength", "StepSize", "GradientSmoothing", "Lattice",
            "Schedule", "BlockSize", "StepsPerLaunch", "ConvergenceThreshold", "MaxIterations",
            "LatticeExtrapolation"}
check(expected <= advanced, "advanced settings behind the gear (missing: %s)" %
      sorted(expected - advanced))
domains = {d.get("name"): d for d in f.iter("InputArrayDomain")}
check(domains.get("material_arrays") is not None and
      domains["material_arrays"].get("number_of_components") == "1,3" and
      domains.get("index_arrays") is not None and
      domains["index_arrays"].get("number_of_components") == "1",
      "array domains: 1 or 3 components (material), 1 (index)")
for prop, domain in (("Scattering", "material_arrays"), ("Absorption", "material_arrays"),
                     ("RefractiveIndex", "index_arrays")):
    p = next(x for x in properties(f) if x.get("name") == prop)
    d = p.find("ArrayListDomain")
    check(d is not None and d.get("input_domain_name") == domain, "%s lists %s" % (prop, domain))
light = next(g for g in groups if g.get("label") == "Key light")
functions = {m.get("function"): m.get("name") for m in light.findall("Property")}
check(light.get("panel_widget") == "InteractiveLight" and
      set(functions) == {"Positional", "WorldPosition", "FocalPoint", "ConeAngle", "LightColor"},
      "key light group: InteractiveLight with %s" % sorted(functions))
xml_names = {p.get("name") for p in properties(f)}
check({"LightSwitch", "LightType", "Positional"} <= xml_names,
      "the properties the light widget reads by name (LightSwitch, LightType, Positional)")
hints = f.find("Hints")
rtype = hints.find("RepresentationType")
check(rtype is not None and rtype.get("type") == "Refractive Scattering" and
      rtype.get("port") == "0", "port 0 shown with the representation by default")
view = hints.find("View")
check(view is not None and view.get("type") == "None" and view.get("port") == "1",
      "port 1 (image) not shown in a view")
ext = reprs.find(".//Extension[@name='UniformGridRepresentation']/RepresentationType")
check(ext is not None and ext.get("text") == "Refractive Scattering",
      "the representation is offered for vtkImageData")

if failures:
    print("FAILED: %d checks" % len(failures))
    sys.exit(1)
print("server-manager XML: OK")
