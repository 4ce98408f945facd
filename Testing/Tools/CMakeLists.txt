# Handwritten numbers of MNIST digits for the angle reader: the library the
# kernel tests evaluate with, and the tool the training script
# (Scripts/angle-model) renders its lines with.
add_library(GeoSketchDigitCorpus STATIC DigitCorpus.cxx)
set_target_properties(GeoSketchDigitCorpus PROPERTIES POSITION_INDEPENDENT_CODE ON)
target_include_directories(GeoSketchDigitCorpus PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(GeoSketchDigitCorpus PUBLIC GeoSketch::InterpretationKernel PRIVATE PkgConfig::TESSERACT)

add_executable(RenderAngleLines RenderAngleLines.cxx)
target_link_libraries(RenderAngleLines PRIVATE GeoSketchDigitCorpus GeoSketch::InterpretationKernel PkgConfig::TESSERACT)

# A map's typed structures drawn by hand, with handwritten dips
# (Data/maps/drawn).
add_executable(SketchStructures SketchStructures.cxx)
target_include_directories(SketchStructures PRIVATE ${CMAKE_SOURCE_DIR}/Testing/Kernel)
target_link_libraries(SketchStructures PRIVATE GeoSketchDigitCorpus GeoSketch::InterpretationKernel)

# The angle reader's second opinion, a small network (DigitNetwork.h),
# trained on traced MNIST digits (Scripts/angle-model).
add_executable(TrainDigitNetwork TrainDigitNetwork.cxx)
target_link_libraries(TrainDigitNetwork PRIVATE GeoSketchDigitCorpus GeoSketch::InterpretationKernel)

# `geosketch query` for a model built with unit gradients or without the
# check for a turned field: the comparison of those choices on the same
# data (Scripts/peers/claudius.py --geosketch).
add_executable(QueryModelVariant QueryModelVariant.cxx)
target_link_libraries(QueryModelVariant PRIVATE GeoSketch::ImplicitKernel GeoSketch::InterpretationKernel)
