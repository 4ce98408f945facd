# GeoSketch core kernel: documents, JSON I/O, polyline geometry. No VTK.
geosketch_add_kernel(Core
  SOURCES
    DocumentError.cxx DocumentFormat.cxx Geometry2.cxx JsonFields.cxx LargeBuffer.cxx Lithology.cxx ParallelFor.cxx MapDocument.cxx
    MapDocumentIO.cxx PolylineFilters.cxx SectionDocument.cxx RockColors.cxx SegmentPredicates.cxx TextFile.cxx
  HEADERS
    DocumentError.h DocumentFormat.h Geometry2.h JsonFields.h LargeBuffer.h Lithology.h ParallelFor.h MapDocument.h MapDocumentIO.h
    PolylineFilters.h SectionDocument.h RockColors.h SegmentPredicates.h TextFile.h
  PUBLIC_LINK Eigen3::Eigen nlohmann_json::nlohmann_json
  PRIVATE_LINK CGAL::CGAL)
