# Cases and reports of the fluid studies (kinds: see workflow/schemas/studies/).
