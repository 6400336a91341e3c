# The stress campaign: a program, not a CTest test (it runs for minutes); `./dev stress` runs it.
add_executable(stress_campaign stress_campaign.cpp)
target_link_libraries(stress_campaign PRIVATE mortar::llm mortar::session)
mortar_warnings(stress_campaign)
