mortar_module(plan
  SOURCES arrange.cpp carry.cpp continue.cpp continue_ends.cpp structure.cpp surface.cpp supply.cpp tasks.cpp bond.cpp masonry.cpp place.cpp selection.cpp selection_part.cpp refine.cpp move_fit.cpp check.cpp spatial_index.cpp
          planner.cpp motion.cpp arc.cpp stepped.cpp query.cpp query_scene.cpp from_model.cpp
  DEPENDS mortar::primitives mortar::robot)
