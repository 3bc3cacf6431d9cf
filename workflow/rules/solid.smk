# Cases and reports of the solid studies (kinds: see workflow/schemas/studies/).
